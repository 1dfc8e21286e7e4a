"""Continuation is exact: 200 steps in one run, 100 + 100 in two runs, and
100 + write_restart + read_restart + 100, and a restart file written by
`restart` in the middle of a run, read + 100, give identical particle states.
Bit-identity needs the same neighbour lists, so the lists are rebuilt every
step here ('check no'); with the usual 'check yes' a new run rebuilds them
at its start and the summation order changes: then the states agree to
round-off, which the second half of the test bounds."""

import os
import tempfile
from lmprun import run, check, SOURCE_DIR
from dsph_inputs import ELASTIC_BLOCK

inp = ELASTIC_BLOCK
pot = os.path.join(SOURCE_DIR, "potentials")


def final_state(mode, np=1, check_neigh="no"):
    d = tempfile.mkdtemp(prefix="dsph_restart_")
    v = {"potdir": pot, "check": check_neigh}
    if mode == "read":
        run(inp, np=np, cwd=d, variables=dict(v, mode="write"))
    if mode == "read_midrun":
        # restart file written by 'restart N' in the middle of a run
        run(inp, np=np, cwd=d, variables=dict(v, mode="midrun"))
        mode = "read"
        v = dict(v, rfile="r1.restart")
    run(inp, np=np, cwd=d, variables=dict(v, mode=mode))
    with open(os.path.join(d, "final.dump")) as f:
        lines = f.read().split("ITEM: ATOMS")[1].splitlines()[1:]
    return [list(map(float, l.split())) for l in lines if l.strip()]


plain = final_state("plain")
check(len(plain) > 300, "{} particles dumped".format(len(plain)))
moved = max(abs(a[4]) for a in plain)
check(moved > 0.1, "particles move (max |vx| {:.3g})".format(moved))
for mode in ("split", "read", "read_midrun"):
    other = final_state(mode)
    check(len(other) == len(plain), "{}: same particle count".format(mode))
    worst = max(abs(a - b) for ra, rb in zip(plain, other) for a, b in zip(ra, rb))
    check(worst == 0.0, "{}: identical ids, positions, velocities, densities (max diff {:.3g})"
          .format(mode, worst))

# usual neighbour settings: round-off only
plain = final_state("plain", check_neigh="yes")
for mode in ("split", "read"):
    other = final_state(mode, check_neigh="yes")
    worst = max(abs(a - b) / max(abs(b), 1e-3) for ra, rb in zip(plain, other) for a, b in zip(ra[1:], rb[1:]))
    check(worst < 1e-9, "{} with check yes: relative difference {:.2e} < 1e-9".format(mode, worst))
