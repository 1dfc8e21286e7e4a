"""The repository is self-contained: no file in it (tracked, or new and not
ignored) names a path into a `shared` folder beside or inside the checkout,
and the El Centro record it carries is the original text (sha256).

"shared" alone is not flagged ("shared library" is fine); only path forms
are: a parent-directory `shared` component, a `shared` folder followed by
`data`, and the same two written as separate quoted components of a path
join (os.path.join)."""

import hashlib
import os
import re
import subprocess

from lmprun import check, fail, SOURCE_DIR

RECORD = os.path.join("data", "accelerograms", "elcentro_1940_ns.at2")
RECORD_SHA256 = "e096f0458ae7565ac8e9fac80eda018e4715a357ea4c14504ce1cfa6556c53a6"

# written so that this file's own source does not match them
PATTERNS = [
    re.compile(r"\.\.[/\\]+shared\b"),
    re.compile(r"\bshared[/\\]+data\b"),
    re.compile(r"""["']\.\.["']\s*,\s*["']shared["']"""),
    re.compile(r"""["']shared["']\s*,\s*["']data["']"""),
]
SKIP_DIRS = {".git", "__pycache__"}


def repository_files():
    """Tracked files plus untracked ones git does not ignore; without git
    (an unpacked archive) every file outside .git and build folders."""
    try:
        out = subprocess.run(["git", "-C", SOURCE_DIR, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, check=True).stdout
        return [p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for root, dirs, names in os.walk(SOURCE_DIR):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")
                   and not os.path.exists(os.path.join(root, d, "CMakeCache.txt"))]
        files += [os.path.relpath(os.path.join(root, n), SOURCE_DIR) for n in names]
    return files


files = repository_files()
check(len(files) > 50 and "CMakeLists.txt" in files,
      "{} repository files to scan".format(len(files)))
hits = []
for rel in files:
    path = os.path.join(SOURCE_DIR, rel)
    if not os.path.isfile(path):    # deleted in the working tree
        continue
    with open(path, "rb") as f:
        data = f.read()
    if b"\0" in data[:8192]:
        continue
    for n, line in enumerate(data.decode("utf-8", errors="replace").splitlines(), 1):
        if any(p.search(line) for p in PATTERNS):
            hits.append("{}:{}: {}".format(rel, n, line.strip()[:120]))
if hits:
    fail("{} line(s) refer to a path outside the repository:\n  {}".format(len(hits), "\n  ".join(hits)))
check(True, "no file refers to a shared folder outside the repository")

path = os.path.join(SOURCE_DIR, RECORD)
check(os.path.isfile(path), "{} is in the repository".format(RECORD))
with open(path, "rb") as f:
    digest = hashlib.sha256(f.read()).hexdigest()
check(digest == RECORD_SHA256, "{} sha256 {} (expected {})".format(RECORD, digest, RECORD_SHA256))
