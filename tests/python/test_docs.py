# GRANULAR_WET (GPL-2.0): the user docs point at what exists. Every figure and table an rst page
# includes is in doc/, and every repository path the docs and the README name (an input script, a
# grid, a tool) is in the repository, so that a command copied from them runs.
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(ROOT, "doc")
PAGES = sorted(os.path.join(DOC, f) for f in os.listdir(DOC) if f.endswith((".rst", ".inc")))
PATH = re.compile(r"(?<![\w/.~$-])((?:examples|tools|python|tests|src)/[\w./-]*\w)")


def _read(p):
    with open(p, encoding="utf-8") as f:
        return f.read()


@pytest.mark.parametrize("page", PAGES, ids=os.path.basename)
def test_included_files_exist(page):
    for m in re.finditer(r"^\s*\.\. (?:image|include|literalinclude|figure):: +(\S+)", _read(page), re.M):
        assert os.path.exists(os.path.join(os.path.dirname(page), m.group(1))), (page, m.group(1))


@pytest.mark.parametrize("page", PAGES + [os.path.join(ROOT, "README.md")], ids=os.path.basename)
def test_named_repository_paths_exist(page):
    # a placeholder in capitals (cases/NAME.json) stands for any file of its folder
    missing = sorted({m.group(1) for m in PATH.finditer(_read(page))
                      if not os.path.exists(os.path.join(ROOT, re.sub(r"/[A-Z]+(\.\w+)?$", "", m.group(1))))})
    assert not missing, missing
