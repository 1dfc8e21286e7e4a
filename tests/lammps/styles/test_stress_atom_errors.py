"""compute dsph/stress/atom refuses bad input with messages that name the
command and what is allowed (src/DAMAGE-SPH/compute_dsph_stress_atom.cpp):
a missing or wrong value of `stress`, an unknown keyword, and a run without
pair_style dsph/solid. (Its check for fix dsph/integrate cannot be reached
from an input: pair_style dsph/solid, initialised before the computes,
stops first with its own message that it requires the fix.) Each case is checked
against the same input with the bad part put right, which must run and
give the compute's columns, so that an error cannot come from elsewhere."""

from lmprun import run, check
from dsph_inputs import BLOCK_2D, SOLIDS

HEAD = BLOCK_2D.format(units="si")
PAIR = "pair_style dsph/solid 0.01\npair_coeff * * {} steel_like\n".format(SOLIDS)
FIX = "fix int all dsph/integrate\n"
TAIL = "compute mx all reduce max c_s[2]\nthermo_style custom step c_mx\ntimestep 1e-7\nrun 0\n"


def error_line(out):
    for line in out.splitlines():
        if line.startswith("ERROR"):
            return line
    return ""


cases = [
    # (what, bad script, good script, the text of the error)
    ("keyword stress without a value",
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom stress\n" + TAIL,
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom stress undamaged\n" + TAIL,
     "Compute dsph/stress/atom: keyword stress needs damaged or undamaged"),
    ("a wrong value of stress",
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom stress total\n" + TAIL,
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom stress damaged\n" + TAIL,
     "Compute dsph/stress/atom: stress must be damaged or undamaged, got 'total'"),
    ("an unknown keyword",
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom principal yes\n" + TAIL,
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom\n" + TAIL,
     "Compute dsph/stress/atom: unknown keyword 'principal' (allowed: stress)"),
    ("no pair_style dsph/solid",
     HEAD + "pair_style zero 0.02\npair_coeff * *\nfix nve all nve\n"
     "compute s all dsph/stress/atom\n" + TAIL,
     HEAD + PAIR + FIX + "compute s all dsph/stress/atom\n" + TAIL,
     "Compute dsph/stress/atom requires pair_style dsph/solid"),
]
for what, bad, good, text in cases:
    out = run(bad, expect_fail=True)
    err = error_line(out)
    check(text in err, "{}: the error says '{}' ({})".format(what, text, err.strip()), out)
    out = run(good)
    check("ERROR" not in out and "c_mx" in out, "{}, put right: runs with the compute".format(what), out)
