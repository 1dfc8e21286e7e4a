"""Restart with everything (tests/lammps/styles/in.restart_full): a block of
damageable rock with Weibull flaws, shaken by fix dsph/ground, under
gravity, with artificial viscosity and stress and a fix dsph/spectrum with
append yes. run 2N must equal run N + write_restart + (another LAMMPS
process) read_restart + run N, on 1 and on 2 ranks, and across rank counts
(written on 1, read on 2 and vice versa). Compared: per atom x, y, vx, vy,
rho, D, S (xx yy zz xy), the flaw thresholds; the integrator's capped count,
viscous and fracture dissipation (f_int[2], [4], [5]); the ground work
(f_shake); the simulated time; the spectrum file.

On the same rank count everything must be bit-identical (the neighbour
lists are rebuilt every step and atoms are not sorted, so the summation
order is the same). Across rank counts the pair sums are added in another
order. The Grady-Kipp rate switches on discontinuously where the strain
crosses a particle's flaw threshold, so a last-bit difference can switch a
particle a step earlier and grow: the atoms differ by up to 1.1e-12 of a
column's largest magnitude (vy; 1.9e-15 with another realisation of the
round-off, and the uninterrupted runs on 1 and 2 ranks differ by 8e-13 in
one build, 8e-16 in the next), the accumulators by 3.2e-14 relative, the
spectrum file by 7.7e-20 of a column's largest PSD; checked at 1e-10,
1e-12 and 1e-17, far below what a state lost in the restart would do
(O(1) in the damaged particles). Before the fixes this test
caught, the spectrum record started anew after read_restart, the time
started at 0, and on 2 ranks the accumulators differed in the last bits
(the totals went to rank 0; now each rank's partial sums are restored)."""

import os
import tempfile

from lmprun import run, check, fail, SOURCE_DIR

here = os.path.dirname(os.path.abspath(__file__))
inp = os.path.join(here, "in.restart_full")
pot = os.path.join(SOURCE_DIR, "potentials")
NSTEPS = 400
ATOM_TOL, ACC_TOL, SPEC_TOL = 1e-10, 1e-12, 1e-17


def lmp(mode, np, rfile=None):
    d = tempfile.mkdtemp(prefix="dsph_restart_full_")
    v = {"potdir": pot, "mode": mode, "nsteps": NSTEPS}
    if rfile:
        v["rfile"] = rfile
    out = run(inp, np=np, cwd=d, variables=v)
    final = [l for l in out.splitlines() if l.startswith("FINAL ")]
    if len(final) != 1:
        fail("no FINAL line ({} {} ranks)".format(mode, np), out)
    acc = {k: float(x) for k, x in (t.split("=") for t in final[0].split()[1:])}
    with open(os.path.join(d, "final.dump")) as f:
        body = f.read().split("ITEM: ATOMS")[1].splitlines()
    cols = body[0].split()
    atoms = [list(map(float, l.split())) for l in body[1:] if l.strip()]
    with open(os.path.join(d, "spectrum.dat")) as f:
        spec = f.read()
    return {"dir": d, "acc": acc, "cols": cols, "atoms": atoms, "spec": spec, "out": out}


def spectrum_rows(text):
    return [list(map(float, l.split())) for l in text.splitlines() if l and not l.startswith("#")]


def atom_diff(a, b):
    """largest |a - b| of each column over the atoms, relative to the column's largest |a|"""
    worst, where = 0.0, None
    for j, name in enumerate(a["cols"]):
        scale = max(abs(r[j]) for r in a["atoms"]) or 1.0
        d = max(abs(ra[j] - rb[j]) for ra, rb in zip(a["atoms"], b["atoms"])) / scale
        if d > worst:
            worst, where = d, name
    return worst, where


def spectrum_diff(a, b):
    ra, rb = spectrum_rows(a["spec"]), spectrum_rows(b["spec"])
    if len(ra) != len(rb):
        return float("inf")
    worst = 0.0
    for j in range(len(ra[0])):
        scale = max(abs(r[j]) for r in ra) or 1.0
        worst = max(worst, max(abs(x[j] - y[j]) for x, y in zip(ra, rb)) / scale)
    return worst


plain = {np: lmp("plain", np) for np in (1, 2)}
written = {np: lmp("write", np) for np in (1, 2)}

# the run exercises what the restart must carry
p = plain[1]
icol = {c: i for i, c in enumerate(p["cols"])}
D = [r[icol["d_dsph_damage"]] for r in p["atoms"]]
eps = [r[icol["d_dsph_eps_min"]] for r in p["atoms"]]
half = written[1]["acc"]
check(sum(1 for x in D if x > 0) > 50 and max(D) == 1.0,
      "{} of {} particles damaged, some fully".format(sum(1 for x in D if x > 0), len(D)))
check(min(eps) < 0.9 * max(eps), "Weibull flaws: thresholds from {:.3g} to {:.3g}".format(min(eps), max(eps)))
check(0 < half["capped"] < p["acc"]["capped"] and 0 < half["efrac"] < 0.5 * p["acc"]["efrac"],
      "damage grows after the restart point: capped {:g} -> {:g}, fracture dissipation {:.4g} -> {:.4g} J"
      .format(half["capped"], p["acc"]["capped"], half["efrac"], p["acc"]["efrac"]))
check(half["ediss"] > 0 and p["acc"]["work"] > half["work"] > 0,
      "viscous dissipation {:.4g} J and ground work {:.4g} -> {:.4g} J".format(
          half["ediss"], half["work"], p["acc"]["work"]))
check("# 81 samples every 5 steps, steps 0 to {}".format(NSTEPS) in p["spec"],
      "uninterrupted spectrum record: 81 samples over steps 0 to {}".format(NSTEPS))

for wnp, rnp in ((1, 1), (2, 2), (1, 2), (2, 1)):
    r = lmp("read", rnp, rfile=os.path.join(written[wnp]["dir"], "full.restart"))
    what = "written on {} rank(s), read on {}".format(wnp, rnp)
    check(len(r["atoms"]) == len(p["atoms"]), "{}: same atoms".format(what))
    if wnp == rnp:
        ref = plain[wnp]
        check(r["atoms"] == ref["atoms"],
              "{}: x, v, rho, D, S, eps_min of every atom bit-identical to run {}".format(what, NSTEPS))
        check(r["acc"] == ref["acc"],
              "{}: capped count, viscous and fracture dissipation, ground work, time bit-identical ({})"
              .format(what, r["acc"]))
        check(r["spec"] == ref["spec"], "{}: spectrum file identical".format(what), r["spec"][:600])
    else:
        # the uninterrupted run that wrote the file is the reference
        ref = plain[wnp]
        worst, where = atom_diff(ref, r)
        check(worst < ATOM_TOL, "{}: atoms within round-off: {:.2e} of the column's largest value ({}) < {}"
              .format(what, worst, where, ATOM_TOL))
        check(r["acc"]["capped"] == ref["acc"]["capped"] and r["acc"]["time"] == ref["acc"]["time"],
              "{}: same capped count {:g} and time {}".format(what, r["acc"]["capped"], r["acc"]["time"]))
        accd = max(abs(r["acc"][k] - ref["acc"][k]) / abs(ref["acc"][k]) for k in ("ediss", "efrac", "work"))
        check(accd < ACC_TOL, "{}: dissipations and ground work within {:.2e} < {}".format(what, accd, ACC_TOL))
        sd = spectrum_diff(ref, r)
        check(sd < SPEC_TOL, "{}: spectrum within {:.2e} of each column's largest value < {}"
              .format(what, sd, SPEC_TOL))
