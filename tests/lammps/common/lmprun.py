"""Helpers for the LAMMPS-driven tests: run an input through an lmp
executable (optionally under mpirun), parse thermo blocks and VERIFY lines,
copy examples into a temporary tree.

Run as a script it is the launcher ctest starts every LAMMPS test with
(tests/CMakeLists.txt):

    python3 lmprun.py SANDBOX TEST_SCRIPT [ARGS...]

The tests import this module, dsph_inputs and lammps2025 (all in
tests/lammps/common) and dsph_analysis (python/) through the PYTHONPATH
CTest sets.

SANDBOX (a folder of the build tree, one per test) is wiped and created
afresh, becomes the test's TMPDIR (so every tempfile.mkdtemp of the test,
and mpirun's session files, land in it) and is removed again when the test
passes (kept for a look when it fails). Nothing an earlier run left there
can be read, and a test that relies on a file outside its own temporary
tree fails instead of passing where an earlier run happened to leave it.

run() also refuses, with or without the launcher:
- a working directory in the source tree (outside the build tree): outputs
  would land in the repository and files of earlier runs would be read;
- an input (or -var value) whose relative path with '..' leads out of the
  temporary copy the run works in (the test's mkdtemp folder) to a file
  that exists there before the run (read from outside: a leftover, or the
  repository's file reached by accident) or after it (written outside)."""

import os
import re
import runpy
import shutil
import subprocess
import sys
import tempfile

LMP = os.environ.get("DSPH_LMP", "build/lmp")
MPIRUN = os.environ.get("DSPH_MPIRUN", "mpirun")
SOURCE_DIR = os.environ.get("DSPH_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))))
BUILD_DIR = os.environ.get("DSPH_BUILD_DIR", "")
SANDBOX = os.environ.get("DSPH_TEST_SANDBOX", "")
MPI_FLAGS = ["--allow-run-as-root", "--oversubscribe"]

# outputs the examples write next to their inputs (.gitignore), and logs:
# never copied, so that a copy holds no file of an earlier run
EXAMPLE_OUTPUTS = ("log.*", "*.dump", "*.dat", "*.data", "*.png", "*.jpg", "*.mp4", "*.restart",
                   "*.npz", "runs", "__pycache__")


def _norm(path):
    return os.path.normpath(os.path.abspath(path))


def inside(path, root):
    """path lies in root (lexically: a link inside root counts as inside)"""
    path, root = _norm(path), _norm(root)
    return path == root or path.startswith(root.rstrip(os.sep) + os.sep)


def copy_root(cwd):
    """The temporary tree a run in cwd works in: the top folder below the
    system temporary folder (a test's mkdtemp, e.g. an example_tree()), or
    cwd itself elsewhere."""
    cwd, tmp = _norm(cwd), _norm(tempfile.gettempdir())
    if inside(cwd, tmp) and cwd != tmp:
        return os.path.join(tmp, os.path.relpath(cwd, tmp).split(os.sep)[0])
    return cwd


RELPATH_RE = re.compile(r"""[^\s'"=]*\.\.[/\\][^\s'"]*""")


def escaping_paths(cwd, texts):
    """{relative path: absolute path} of the paths with '..' in texts that,
    taken from cwd as LAMMPS takes them, lead out of copy_root(cwd)."""
    root = copy_root(cwd)
    found = {}
    for text in texts:
        for tok in RELPATH_RE.findall(text):
            tok = tok.strip("()[]{},;&")
            if not tok or os.path.isabs(tok):
                continue
            full = _norm(os.path.join(cwd, tok))
            if not inside(full, root):
                found[tok] = full
    return found


def check_workdir(cwd, texts=()):
    """Fail when a run in cwd would write into the source tree, or when a
    relative path in texts reads a file outside the run's temporary tree.
    Returns the escaping paths that do not exist yet (check them after the
    run with check_written)."""
    cwd = _norm(cwd)
    in_build = bool(BUILD_DIR) and inside(cwd, BUILD_DIR)
    in_sandbox = bool(SANDBOX) and inside(cwd, SANDBOX)
    if inside(cwd, SOURCE_DIR) and not (in_build or in_sandbox):
        fail("a run in {} (the source tree): its outputs would land in the repository and files "
             "of earlier runs there would be read; run it in a temporary copy "
             "(lmprun.example_copy)".format(cwd))
    if SANDBOX and not (in_sandbox or in_build):
        fail("a run in {}, outside the test's temporary folder {} and the build tree".format(
            cwd, SANDBOX))
    esc = escaping_paths(cwd, texts)
    read = ["{} (= {})".format(k, v) for k, v in sorted(esc.items()) if os.path.exists(v)]
    if read:
        fail("relative path(s) in the input lead out of the temporary copy {} to existing "
             "files: {}; the test would pass only where they happen to be".format(
                 copy_root(cwd), ", ".join(read)))
    return [v for v in esc.values() if not os.path.exists(v)]


def check_written(paths, out=None):
    made = [p for p in paths if os.path.exists(p)]
    if made:
        fail("the run wrote outside its temporary copy: {}".format(", ".join(made)), out)


def example_tree(folders=None, exclude=()):
    """A fresh temporary tree laid out like the repository: examples/<f>
    for each of folders (all examples without exclude when None), with
    potentials/ and data/ copied beside examples/, so that the inputs'
    relative paths (../../potentials/...) resolve inside the copy and their
    outputs stay out of the repository. No output of an earlier run is
    copied. Returns the top of the tree."""
    top = tempfile.mkdtemp(prefix="dsph_tree_")
    src = os.path.join(SOURCE_DIR, "examples")
    if folders is None:
        folders = [f for f in sorted(os.listdir(src))
                   if os.path.isdir(os.path.join(src, f)) and f not in exclude]
    for f in folders:
        shutil.copytree(os.path.join(src, f), os.path.join(top, "examples", f),
                        ignore=shutil.ignore_patterns(*EXAMPLE_OUTPUTS))
    for d in ("potentials", "data"):
        shutil.copytree(os.path.join(SOURCE_DIR, d), os.path.join(top, d))
    return top


def example_copy(folder):
    """examples/<folder> in a fresh example_tree(): the folder to run its
    inputs in."""
    return os.path.join(example_tree([folder]), "examples", folder)


def patched_example(folder, name, anchor, insert, new_name, append=""):
    """A copy of examples/<folder>/<name> (in example_copy(folder)) with
    `insert` put before its one line `anchor` and `append` at its end,
    written as new_name. Returns (cwd, path)."""
    cwd = example_copy(folder)
    with open(os.path.join(cwd, name)) as f:
        text = f.read()
    if text.count(anchor) != 1:
        fail("{} has no single line '{}'".format(name, anchor.strip()))
    path = os.path.join(cwd, new_name)
    with open(path, "w") as f:
        f.write(text.replace(anchor, insert + anchor) + append)
    return cwd, path


def run(inp, np=1, lmp=None, variables=None, cwd=None, expect_fail=False, timeout=600,
        extra_args=None):
    """Run LAMMPS on input file `inp` (path) or script text (str with newlines)
    in cwd (default: a fresh temporary folder). Returns the combined screen
    output. Fails the test on an unexpected exit status, on a run that does
    not end within `timeout` seconds (a hang guard, not a speed check) and
    on the path checks of check_workdir()."""
    lmp = lmp or LMP
    tmpdir = cwd or tempfile.mkdtemp(prefix="dsph_test_")
    if "\n" in inp:
        path = os.path.join(tmpdir, "in.test")
        with open(path, "w") as f:
            f.write(inp)
        inp = path
    cmd = [lmp, "-in", inp, "-log", "none", "-nocite"]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    cmd += extra_args or []
    with open(os.path.join(tmpdir, inp)) as f:    # lmp reads inp from tmpdir
        texts = [f.read()] + [str(v) for v in (variables or {}).values()] + list(extra_args or [])
    unwritten = check_workdir(tmpdir, texts)
    if np > 1 or os.environ.get("DSPH_ALWAYS_MPIRUN"):
        cmd = [MPIRUN] + MPI_FLAGS + ["-np", str(np)] + cmd
    try:
        p = subprocess.run(cmd, cwd=tmpdir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, universal_newlines=True)
    except subprocess.TimeoutExpired as e:
        part = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        fail("{} did not end within {} s (hang guard)".format(" ".join(cmd), timeout), part)
    out = p.stdout
    check_written(unwritten, out)
    if expect_fail:
        if p.returncode == 0 and "ERROR" not in out:
            fail("expected an error from {} but it succeeded".format(" ".join(cmd)), out)
    elif p.returncode != 0:
        fail("{} exited with {}".format(" ".join(cmd), p.returncode), out)
    return out


def fail(msg, out=None):
    if out is not None:
        sys.stdout.write(out[-6000:] + "\n")
    sys.stdout.write("FAIL: " + msg + "\n")
    sys.exit(1)


def check(cond, msg, out=None):
    if not cond:
        fail(msg, out)
    print("ok: " + msg)


def thermo(out):
    """The thermo blocks of a log, each a list of dicts keyed by column name."""
    blocks = []
    lines = out.splitlines()
    i = 0
    while i < len(lines):
        cols = lines[i].split()
        if cols and cols[0] == "Step":
            rows = []
            i += 1
            while i < len(lines):
                vals = lines[i].split()
                if len(vals) != len(cols):
                    break
                try:
                    rows.append({c: float(v) for c, v in zip(cols, vals)})
                except ValueError:
                    break
                i += 1
            blocks.append(rows)
        else:
            i += 1
    if not blocks:
        fail("no thermo output found", out)
    return blocks


VERIFY_RE = re.compile(r"^VERIFY\s+(\S+)\s+(.*)$")


def verify_lines(out):
    """{name: {key: float}} from 'VERIFY name key=value ...' lines."""
    res = {}
    for line in out.splitlines():
        m = VERIFY_RE.match(line.strip())
        if m:
            kv = {}
            for tok in m.group(2).split():
                if "=" in tok:
                    k, v = tok.split("=", 1)
                    try:
                        kv[k] = float(v)
                    except ValueError:
                        kv[k] = v
            res[m.group(1)] = kv
    return res


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def main(argv):
    """The launcher: python3 lmprun.py SANDBOX TEST_SCRIPT [ARGS...] (see the top)."""
    if len(argv) < 3:
        sys.stderr.write("usage: lmprun.py SANDBOX TEST_SCRIPT [ARGS...]\n")
        return 2
    sandbox, script = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    shutil.rmtree(sandbox, ignore_errors=True)
    if os.path.exists(sandbox):
        sys.stderr.write("lmprun.py: cannot wipe {}\n".format(sandbox))
        return 2
    os.makedirs(sandbox)
    for k in ("TMPDIR", "TMP", "TEMP"):
        os.environ[k] = sandbox
    os.environ["DSPH_TEST_SANDBOX"] = sandbox
    tempfile.tempdir = None
    sys.argv = [script] + argv[3:]
    sys.stdout.flush()
    try:
        runpy.run_path(script, run_name="__main__")
        code = 0
    except SystemExit as e:
        if e.code is None or isinstance(e.code, int):
            code = e.code or 0
        else:
            sys.stdout.write(str(e.code) + "\n")
            code = 1
    sys.stdout.flush()
    if code == 0:
        shutil.rmtree(sandbox, ignore_errors=True)
    else:
        print("lmprun.py: the test's temporary folder is kept: {}".format(sandbox))
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv))
