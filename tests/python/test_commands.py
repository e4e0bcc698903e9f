# GRANULAR_WET (GPL-2.0): the commands of README.md and of the doc pages run as written, from the
# repository's folder of a fresh clone after the README's set-up. Every command's files exist (the
# script it runs, its -in, --grid, --points, GRID=, OUT=, the folder it cd's into); the quick ones run
# and exit 0: the campaign's report and studies on the committed results (whose regenerated tables
# and CSVs must then equal the committed ones), python3 -m granular_wet, the campaign script on a
# finished grid, and each python script's argument parser (--help). They run in a mirror of the
# repository (links to the committed results, real folders for what the commands write), so that
# the tree itself is not touched.
import json
import os
import re
import shlex
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DOC = os.path.join(ROOT, "doc")
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
PAGES = [os.path.join(ROOT, "README.md")] + sorted(
    os.path.join(DOC, f) for f in os.listdir(DOC) if f.endswith(".rst"))
#: An inline literal that is a command (a path in prose is checked by test_docs.py)
INLINE_COMMAND = re.compile(r"^(?:[A-Z_]+=\S+ )*(?:bash|/usr/bin/python3|python3|lmp|mpirun|nice) ")
#: Options whose value is an existing file or folder
FILE_OPTIONS = {"-in", "--grid", "--points", "--input", "--base-grid", "--base-points", "--plugin"}
FILE_ENV = {"GRID", "OUT"}


def _blocks(page):
    """(where, [logical line, ...]) of each shell block and inline command of a page."""
    text = open(page, encoding="utf-8").read()
    lines = text.split("\n")
    out = []
    if page.endswith(".md"):
        for m in re.finditer(r"^```(?:bash|sh)\n(.*?)^```", text, re.M | re.S):
            out.append(("%s:%d" % (os.path.basename(page), text[:m.start()].count("\n") + 1),
                        m.group(1).split("\n")))
        inline = re.finditer(r"`([^`\n]+)`", text)
    else:
        i = 0
        while i < len(lines):
            m = re.match(r"^(\s*)\.\. code-block:: *(bash|sh|console)\s*$", lines[i])
            if not m:
                i += 1
                continue
            start, i, block = i + 1, i + 1, []
            while i < len(lines) and (not lines[i].strip() or lines[i].startswith(m.group(1) + "   ")):
                block.append(lines[i])
                i += 1
            out.append(("%s:%d" % (os.path.basename(page), start), block))
        # inline ``...`` literals, which may wrap over lines
        inline = re.finditer(r"``([^`]+?)``", text)
    for m in inline:
        cmd = " ".join(m.group(1).split())
        if INLINE_COMMAND.match(cmd):
            out.append(("%s:%d (inline)" % (os.path.basename(page), text[:m.start()].count("\n") + 1), [cmd]))
    result = []
    for where, block in out:
        logical, cur = [], ""
        for line in block:
            s = line.strip()
            if s.endswith("\\"):
                cur += s[:-1] + " "
                continue
            cur += s
            if cur.strip() and not cur.strip().startswith("#"):
                logical.append(cur.strip())
            cur = ""
        if logical:
            result.append((where, logical))
    return result


BLOCKS = [b for p in PAGES for b in _blocks(p)]


def _placeholder(tok):
    # DIR, G, STEM, <tag>, [--run ...], $c, a path of another work tree (made by the block)
    return (any(c in tok for c in "<>[]$*|") or tok.startswith("../") or "/path/" in tok
            or re.search(r"(^|/)[A-Z][A-Z_]{0,11}(\.\w+)?$", tok) is not None)


def _tokens(line):
    lex = shlex.shlex(line, posix=True, punctuation_chars=True)
    lex.whitespace_split = True
    return list(lex)  # comments (#) dropped


def _simple_commands(line):
    cur = []
    for t in _tokens(line) + [";"]:
        if t and set(t) <= set("&;|()"):
            if cur:
                yield cur
            cur = []
        elif not cur and t in ("do", "then", "else"):
            continue
        else:
            cur.append(t)


def _named_files(cmd):
    """The files and folders a simple command names (as written: relative to its folder)."""
    env = {}
    while cmd and re.match(r"^[A-Za-z_]\w*=", cmd[0]):
        k, v = cmd[0].split("=", 1)
        env[k] = v
        cmd = cmd[1:]
    files = [v for k, v in env.items() if k in FILE_ENV]
    while cmd and cmd[0] in ("nice", "mpirun"):  # nice -n 10 ..., mpirun -np N ...
        cmd = cmd[3:] if len(cmd) > 2 and cmd[1] in ("-n", "-np") else cmd[1:]
    if not cmd:
        return files
    prog, args = cmd[0], cmd[1:]
    if prog in ("bash", "sh", "source", ".") and args:
        files.append(args[0])
    elif os.path.basename(prog).startswith("python") and args:
        if args[0] == "-m":
            mod = args[1].split(".")
            if mod[0] == "granular_wet":
                files.append(os.path.join(ROOT, "python", *mod[:-1], mod[-1] + ".py")
                             if len(mod) > 1 else os.path.join(ROOT, "python", "granular_wet", "__main__.py"))
        elif not args[0].startswith("-"):
            files.append(args[0])
    elif prog == "cd" and args:
        files.append(args[0])
    for k, v in zip(args, args[1:]):
        if k in FILE_OPTIONS:
            files.append(v)
    return [f for f in files if not _placeholder(f)]


def _commands():
    """(where, folder relative to the repository, context lines, line) of every command; the lines
    of a synopsis (a block with [optional] or <placeholder> arguments) have where ending in '*'."""
    out = []
    for where, block in BLOCKS:
        if any(re.search(r"\[-|<\w", l) for l in block):
            where += " (synopsis)"
        cwd, context = ".", []
        for line in block:
            first = _tokens(line)
            if first[:1] == ["cd"] and len(first) == 2:
                out.append((where, cwd, list(context), line))
                cwd = os.path.normpath(os.path.join(cwd, first[1]))
                continue
            out.append((where, cwd, list(context), line))
            if first[:1] in (["source"], ["."], ["export"]):
                context.append(line)
    return out


COMMANDS = _commands()


def test_commands_found():
    # the README's set-up, report and campaign, and the pages' report and studies are among them
    lines = [c[3] for c in COMMANDS]
    for want in ("bash tools/main_job.sh", "bash tools/test.sh", "granular_wet.campaign report",
                 "bash examples/flow_curves/run_campaign.sh", "granular_wet.campaign sensitivity",
                 "run_bench.py", "run_matrix.py"):
        assert any(want in l for l in lines), want


@pytest.mark.parametrize("where,cwd,context,line", COMMANDS, ids=["%s %s" % (c[0], c[3][:40]) for c in COMMANDS])
def test_named_files_exist(where, cwd, context, line):
    made = set()
    for cmd in _simple_commands(line):
        if cmd[0] == "mkdir":
            made.update(cmd[1:])
            continue
        if cmd[:2] == ["git", "worktree"]:
            continue
        for f in _named_files(cmd):
            if where.endswith("(synopsis)") and not re.match(r"^(/|(examples|tools|python|doc|tests|src)/)", f):
                continue  # a synopsis's grid.json or log.lammps stands for the user's own
            if f == "build" or f.startswith("build/") or "/build/" in f:
                if not os.path.isdir(os.path.join(ROOT, "build")):
                    continue  # made by tools/setup.sh
            if f in made:
                continue
            path = os.path.normpath(os.path.join(ROOT, cwd, os.path.expanduser(f)))
            assert os.path.exists(path), "%s: %r names %s, which does not exist" % (where, line, f)


# ---------------------------------------------------------------- the quick ones, run as written
def _grid_complete(line):
    env = dict(t.split("=", 1) for t in shlex.split(line) if re.match(r"^[A-Z]+=", t))
    grid = os.path.join(ROOT, env.get("GRID", "examples/flow_curves/campaign.json"))
    out = os.path.join(ROOT, env.get("OUT", "examples/flow_curves/results/campaign"))
    sys.path.insert(0, os.path.join(ROOT, "python"))
    from granular_wet import sweep
    points, _ = sweep.load_grid(grid)
    return all(os.path.exists(os.path.join(out, p["tag"], "result.json")) for p in points)


def _quick(where, line):
    """How to run a command quickly: the line itself, a script's --help, or None (not run)."""
    toks = _tokens(line)
    bare = " ".join(toks)
    if (where.endswith("(synopsis)") or re.search(r"\[|<", bare) or bare.startswith("for ")
            or any(_placeholder(t) for t in toks if not t.startswith("../"))):
        return None  # a synopsis, a loop, or an example with OLD_ROOT in it
    if re.search(r"-m granular_wet(\.campaign)? ", bare + " "):
        if "-m granular_wet.sweep" in bare:
            return None
        return line
    if "run_campaign.sh" in bare:
        if os.path.exists(os.path.join(ROOT, "build", "env.sh")) and _grid_complete(line):
            return line  # every point is done: the sweep only writes its table
        return None
    m = re.search(r"(?:^|\s)((?:examples|tools)/\S+\.py)\b", bare)
    if m:
        return "/usr/bin/python3 %s --help" % m.group(1)
    return None


def _unique(cmds):
    seen, out = set(), []
    for w, cwd, ctx, q in cmds:
        key = (cwd, tuple(ctx), " ".join(_tokens(q)))
        if key not in seen:  # the README's report is also the page's: run it once
            seen.add(key)
            out.append((w, cwd, ctx, q))
    return out


QUICK = _unique([(w, cwd, ctx, _quick(w, l)) for w, cwd, ctx, l in COMMANDS if _quick(w, l)])


def _link_tree(src, dst, real):
    """dst mirrors src: links to src's entries, real folders for the paths in real (relative)."""
    os.makedirs(dst, exist_ok=True)
    for e in os.listdir(src):
        rel = e
        s, d = os.path.join(src, e), os.path.join(dst, e)
        sub = [r[len(rel) + 1:] for r in real if r.startswith(rel + "/")]
        if rel in real or sub:
            _link_tree(s, d, sub + (["*"] if rel + "/*" in real else []))
        elif "*" in real and os.path.isdir(s):
            _link_tree(s, d, [])
        else:
            os.symlink(s, d)


@pytest.fixture(scope="module")
def mirror(tmp_path_factory):
    m = str(tmp_path_factory.mktemp("clone"))
    # the folders the commands write into are real; the point folders inside them are links
    _link_tree(ROOT, m, ["doc", "examples/flow_curves/results/*"])
    os.makedirs(os.path.join(m, "runs"), exist_ok=True)
    bin_dir = os.path.join(m, ".bin")
    os.makedirs(bin_dir)
    os.symlink(PYTHON, os.path.join(bin_dir, "python3"))  # Debian's python3 is /usr/bin/python3
    return m, bin_dir


@pytest.mark.parametrize("where,cwd,context,line", QUICK, ids=["%s %s" % (c[0], c[3][:50]) for c in QUICK])
def test_quick_command_runs(mirror, where, cwd, context, line):
    m, bin_dir = mirror
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LAMMPS_PLUGIN_PATH")}
    env["PATH"] = bin_dir + os.pathsep + env.get("PATH", "/usr/bin:/bin")
    if re.match(r"^/usr/bin/python3 (examples|tools)/\S+\.py --help$", line):
        context = []  # an argument check needs no set-up
    elif any("build/" in c for c in context) and not os.path.exists(os.path.join(ROOT, "build", "env.sh")):
        pytest.skip("needs build/env.sh (tools/setup.sh)")
    script = "set -e\ncd %s\n%s\n%s\n" % (shlex.quote(os.path.join(m, cwd)), "\n".join(context), line)
    r = subprocess.run(["bash", "-c", script], env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, "%s: %s\n%s%s" % (where, line, r.stdout[-2000:], r.stderr[-2000:])


def test_regenerated_tables_are_the_committed_ones(mirror):
    # after the report and the studies ran (the tests above), every table and CSV they wrote is the
    # committed one: no committed table is stale, and no command overwrote another's table
    m, _ = mirror
    if not any("campaign report" in q[3] for q in QUICK):
        pytest.skip("the report command is not among the commands")
    regenerated = []
    for sub in ("doc", "examples/flow_curves/results"):
        for f in sorted(os.listdir(os.path.join(m, sub))):
            p = os.path.join(m, sub, f)
            if f.endswith((".inc", ".csv")) and not os.path.islink(p):
                regenerated.append(os.path.join(sub, f))
    assert "doc/flow_curves_results.inc" in regenerated, regenerated
    stale = [f for f in regenerated
             if open(os.path.join(m, f)).read() != open(os.path.join(ROOT, f)).read()]
    assert not stale, "regenerated from the committed results, these differ from the committed files: %s" % stale
