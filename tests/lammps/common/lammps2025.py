"""Shared part of the LAMMPS 4 Feb 2025 tests: run the examples' VERIFY
checks through a 4Feb2025 lmp and through build/lmp (Debian's 29Sep2021
library plus the package) and compare every number they print."""

import os
import shutil
import time

from lmprun import run, check, fail, thermo, verify_lines, example_tree as copy_tree, SOURCE_DIR, LMP

CACHE = os.environ.get("DSPH_CACHE", "/var/cache/damage-sph")

# (example folder, input) pairs: every example that runs in seconds
# (plate, rings and koyna take minutes; their own tests cover them)
EXAMPLES = [("absorb", "in.absorb"), ("energy", "in.energy"), ("gradykipp", "in.gradykipp"),
            ("gravity", "in.gravity"), ("interface", "in.interface"), ("interface", "in.press"),
            ("notch", "in.notch"), ("shake", "in.shake"), ("spall", "in.spall"),
            ("spectrum", "in.spectrum"), ("wave", "in.wave")]


def example_tree():
    """A copy of examples/ with potentials/ and data/ beside it, so that the
    inputs' relative paths work and their outputs stay out of the repository."""
    return copy_tree(exclude=("koyna",))


def close(a, b):
    # same code on two LAMMPS versions: equal but for round-off in the last
    # printed digits (tolerance relative to the value, or absolute near 0)
    return abs(a - b) <= 1e-6 * max(abs(a), abs(b)) + 1e-12


def compare_examples(lmp_2025, header="", env=None):
    """Run EXAMPLES through lmp_2025 (input prefixed by `header`) and through
    build/lmp; every VERIFY value must agree."""
    top = example_tree()
    nvalues, maxrel = 0, 0.0
    for folder, inp in EXAMPLES:
        cwd = os.path.join(top, "examples", folder)
        path = os.path.join(cwd, inp)
        t0 = time.time()
        out_ref = run(path, cwd=cwd, lmp=LMP)
        ref = verify_lines(out_ref)
        t1 = time.time()
        if header:
            with open(os.path.join(cwd, "in.2025_" + inp), "w") as f:
                f.write(header + "include " + inp + "\n")
            path = os.path.join(cwd, "in.2025_" + inp)
        out = run(path, cwd=cwd, lmp=lmp_2025)
        new = verify_lines(out)
        t2 = time.time()
        check("LAMMPS (4 Feb 2025" in out, "{}/{} ran in LAMMPS 4 Feb 2025".format(folder, inp), out)
        check(set(ref) == set(new), "{}/{}: the same {} VERIFY lines ({:.1f} s 29Sep2021, "
              "{:.1f} s 4Feb2025)".format(folder, inp, len(ref), t1 - t0, t2 - t1), out)
        # and the last thermo line (every column both versions print)
        last_ref, last_new = thermo(out_ref)[-1][-1], thermo(out)[-1][-1]
        check(set(last_ref) == set(last_new), "{}/{}: same thermo columns".format(folder, inp), out)
        ref = dict(ref, thermo=last_ref)
        new = dict(new, thermo=last_new)
        for name, kv in ref.items():
            for k, v in kv.items():
                w = new[name].get(k)
                if isinstance(v, float):
                    if not isinstance(w, float) or not close(v, w):
                        fail("{}/{} VERIFY {} {}: {} in 29Sep2021, {} in 4Feb2025".format(
                            folder, inp, name, k, v, w), out)
                    nvalues += 1
                    if v != w:
                        maxrel = max(maxrel, abs(v - w) / max(abs(v), abs(w)))
                elif v != w:
                    fail("{}/{} VERIFY {} {}: '{}' in 29Sep2021, '{}' in 4Feb2025".format(
                        folder, inp, name, k, v, w), out)
    check(nvalues > 100, "{} VERIFY and thermo numbers agree between 29Sep2021 and 4Feb2025 "
          "(largest relative difference {:.1e})".format(nvalues, maxrel))
    shutil.rmtree(top, ignore_errors=True)


def style_table():
    import re
    with open(os.path.join(SOURCE_DIR, "src", "DAMAGE-SPH", "dsph_styles.cpp")) as f:
        return re.findall(r'\{"(dsph/[a-z/]+)"', f.read())
