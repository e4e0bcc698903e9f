# GRANULAR_WET (GPL-2.0): make `pytest tests/python` work without PYTHONPATH.
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "python"))
