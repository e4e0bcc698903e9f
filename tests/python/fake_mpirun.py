#!/usr/bin/python3
# GRANULAR_WET test helper (GPL-2.0): stands in for `mpirun -np N cmd ...`: checks -np, runs cmd.
import os
import sys

a = sys.argv[1:]
if len(a) < 3 or a[0] != "-np" or int(a[1]) < 1:
    sys.stderr.write("fake_mpirun: usage: -np N cmd ...\n")
    sys.exit(2)
os.execvp(a[2], a[2:])
