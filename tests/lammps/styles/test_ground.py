"""fix dsph/ground: prescribed ground motion and the work it does.

1. energy balance of the base-shaken block (examples/shake/in.shake):
   W = d(KE + E_el + PE) + E_diss, without and with gravity and for the El
   Centro record, to 5 times the measured error (the balance is exact but
   for the time discretisation), and the same work on 2 MPI ranks;
2. the ground particles follow the analytic motion exactly (sine: every
   amplitude kind and start, positions x - x_ref and velocities);
3. the El Centro record read through the fix gives the ground velocity and
   displacement of an independent integration of the file in Python;
4. restart: write_restart/read_restart continues the motion and the work;
5. malformed accelerogram files and wrong commands give errors that name the
   file, the line and the problem.
"""

import math
import os
import re
import shutil
import tempfile

from lmprun import run, check, fail, verify_lines, thermo, example_copy, SOURCE_DIR
from dsph_inputs import ground_input as base_input, SOLIDS

SHAKE_DIR = example_copy("shake")    # in.shake runs in a temporary copy
ELCENTRO = os.path.join(SOURCE_DIR, "data", "accelerograms", "elcentro_1940_ns.at2")
G0 = 9.80665


# --------------------------------------------------------------------------
# 1. energy balance
# --------------------------------------------------------------------------

def shake(np=1, **variables):
    out = run(os.path.join(SHAKE_DIR, "in.shake"), np=np, cwd=SHAKE_DIR, variables=variables)
    v = verify_lines(out).get("shake_energy_balance")
    if v is None:
        fail("no VERIFY shake_energy_balance line", out)
    m = re.search(r"max damage = (\S+)", out)
    return v, float(m.group(1)) if m else None, out


# measured rel_error: 8.1e-8 (sine), 2.9e-6 (sine, g = 9.81), 1.7e-9 (El
# Centro, 0.6 s); the tolerances are 5 times these
TOL_SINE, TOL_GRAVITY, TOL_ELCENTRO = 4e-7, 1.5e-5, 1e-8

bal, dmax, out = shake()
check(bal["rel_error"] < TOL_SINE,
      "shake energy balance: W = {:.9g} J vs dE + E_diss = {:.9g} J, rel_error {:.2e} < {}"
      .format(bal["measured"], bal["expected"], bal["rel_error"], TOL_SINE), out)
check(bal["measured"] > 0.0, "the ground does positive work on the body")
# the same balance with the energies of compute dsph/energy instead of thermo ke and pe
balc = verify_lines(out).get("shake_energy_balance_compute")
check(balc is not None and balc["rel_error"] < TOL_SINE,
      "compute dsph/energy: its KE + E_el + E_diss balance the work too ({})".format(balc), out)
check(dmax == 0.0, "no damage at this amplitude (max D = {})".format(dmax), out)

bal_g, _, out = shake(g=9.81)
check(bal_g["rel_error"] < TOL_GRAVITY,
      "shake energy balance with gravity: W = {:.9g} J vs {:.9g} J, rel_error {:.2e} < {}"
      .format(bal_g["measured"], bal_g["expected"], bal_g["rel_error"], TOL_GRAVITY), out)

bal_ec, _, out = shake(motion="file", tend=0.6)
check(bal_ec["rel_error"] < TOL_ELCENTRO,
      "shake energy balance, El Centro record (0.6 s): W = {:.9g} J vs {:.9g} J, rel_error {:.2e} < {}"
      .format(bal_ec["measured"], bal_ec["expected"], bal_ec["rel_error"], TOL_ELCENTRO), out)

bal2, _, out = shake(np=2)
check(abs(bal2["measured"] - bal["measured"]) <= 1e-8 * abs(bal["measured"]),
      "2 MPI ranks: same work ({:.12g} vs {:.12g} J)".format(bal2["measured"], bal["measured"]),
      out)


# --------------------------------------------------------------------------
# 2. the ground follows the prescribed motion exactly
# --------------------------------------------------------------------------

def report(tag="end"):
    """print the fix's outputs; dump the ground particles to <tag>.dump"""
    return """
print "GROUND t=$(time:%.17g) ux=$(f_g[5]:%.17g) uy=$(f_g[6]:%.17g) vx=$(f_g[8]:%.17g) vy=$(f_g[9]:%.17g) ax=$(f_g[11]:%.17g) ay=$(f_g[12]:%.17g) W=$(f_g:%.17g)"
write_dump ground custom {}.dump id x y f_g[1] f_g[2] vx vy modify format float %.17g
""".format(tag)


REPORT = report()


def ground_atoms(cwd, tag="end"):
    """min/max over the ground particles of x - x_ref, y - y_ref, vx, vy"""
    with open(os.path.join(cwd, tag + ".dump")) as f:
        lines = f.read().splitlines()
    k = lines.index([l for l in lines if l.startswith("ITEM: ATOMS")][-1])
    cols = lines[k].split()[2:]
    rows = [dict(zip(cols, map(float, l.split()))) for l in lines[k + 1:] if l.strip()]
    if not rows:
        fail("no atoms in " + tag + ".dump")
    ux = [r["x"] - r["f_g[1]"] for r in rows]
    uy = [r["y"] - r["f_g[2]"] for r in rows]
    vx = [r["vx"] for r in rows]
    vy = [r["vy"] for r in rows]
    return dict(uxmax=max(ux), uxmin=min(ux), uymax=max(uy), uymin=min(uy), vxmax=max(vx),
                vxmin=min(vx), vymax=max(vy), vymin=min(vy), n=len(rows),
                xref=sorted((r["f_g[1]"], r["f_g[2]"]) for r in rows))


def parse_kv(out, tag):
    rows = []
    for line in out.splitlines():
        if line.startswith(tag + " "):
            rows.append({k: float(v) for k, v in (t.split("=") for t in line.split()[1:])})
    if not rows:
        fail("no '{}' line in the output".format(tag), out)
    return rows


def sine_expected(kind, start, A, f, phi, t):
    """a, v, u of one component, written out independently of the C++."""
    w = 2.0 * math.pi * f
    # the user's sinusoid is the named quantity in the steady state
    if kind == "acceleration":
        a = lambda s: A * math.sin(w * s + phi)
        vs = lambda s: -A / w * math.cos(w * s + phi)
        us = lambda s: -A / w ** 2 * math.sin(w * s + phi)
    elif kind == "velocity":
        a = lambda s: A * w * math.cos(w * s + phi)
        vs = lambda s: A * math.sin(w * s + phi)
        us = lambda s: -A / w * math.cos(w * s + phi)
    else:
        a = lambda s: -A * w * w * math.sin(w * s + phi)
        vs = lambda s: A * w * math.cos(w * s + phi)
        us = lambda s: A * math.sin(w * s + phi)
    if start == "steady":
        return a(t), vs(t), us(t) - us(0.0)
    # from rest: v(0) = 0, u(0) = 0
    return a(t), vs(t) - vs(0.0), us(t) - us(0.0) - vs(0.0) * t


def close(a, b, scale, rtol=1e-9):
    return abs(a - b) <= rtol * abs(scale) + 1e-14


cases = [("acceleration", "rest", (2.0, 3.0, 0.3), (1.5, 5.0, -1.0)),
         ("velocity", "steady", (0.02, 2.0, 0.7), (0.01, 4.0, 2.0)),
         ("displacement", "rest", (1e-3, 2.5, 0.0), (2e-3, 1.5, 1.2)),
         ("acceleration", "steady", (1.0, 4.0, 1.0), (0.5, 2.0, 0.0))]
dt, nsteps = 0.002, 250
for kind, start, px, py in cases:
    fix_args = "sine x {} {} {} y {} {} {} amplitude {} start {}".format(
        *(px + py + (kind, start)))
    wd = tempfile.mkdtemp(prefix="dsph_ground_")
    out = run(base_input(fix_args, dt) + "run {}\n".format(nsteps) + REPORT, cwd=wd)
    g = parse_kv(out, "GROUND")[-1]
    at = ground_atoms(wd)
    shutil.rmtree(wd, ignore_errors=True)
    T = nsteps * dt
    ax, vx, ux = sine_expected(kind, start, *px, t=T)
    ay, vy, uy = sine_expected(kind, start, *py, t=T)
    uscale = max(abs(ux), abs(uy), 1e-12)
    vscale = max(abs(vx), abs(vy), 1e-12)
    label = "sine {} start {}".format(kind, start)
    check(close(g["t"], T, T, 1e-12), "{}: time {} = {}".format(label, g["t"], T))
    check(close(g["ux"], ux, uscale) and close(g["uy"], uy, uscale),
          "{}: fix reports u = ({:.12g}, {:.12g}) = analytic ({:.12g}, {:.12g})"
          .format(label, g["ux"], g["uy"], ux, uy), out)
    check(close(g["vx"], vx, vscale) and close(g["vy"], vy, vscale),
          "{}: fix reports v = ({:.12g}, {:.12g}) = analytic ({:.12g}, {:.12g})"
          .format(label, g["vx"], g["vy"], vx, vy), out)
    check(close(g["ax"], ax, max(abs(ax), abs(ay))) and close(g["ay"], ay, max(abs(ax), abs(ay))),
          "{}: fix reports a = analytic".format(label), out)
    # every ground particle sits at x_ref + u(T): positions are ~10 m, so
    # round-off in x is ~1e-15 m
    for comp, ue in (("x", ux), ("y", uy)):
        lo, hi = at["u{}min".format(comp)], at["u{}max".format(comp)]
        check(abs(lo - ue) < 1e-12 + 1e-9 * uscale and abs(hi - ue) < 1e-12 + 1e-9 * uscale,
              "{}: all ground particles have {} - {}_ref in [{:.15g}, {:.15g}], analytic {:.15g}"
              .format(label, comp, comp, lo, hi, ue), out)
    for comp, ve in (("x", vx), ("y", vy)):
        lo, hi = at["v{}min".format(comp)], at["v{}max".format(comp)]
        check(abs(lo - ve) <= 1e-14 + 1e-12 * vscale and abs(hi - ve) <= 1e-14 + 1e-12 * vscale,
              "{}: all ground particles have v{} = {:.15g}".format(label, comp, ve), out)

# a one-component sine holds the other directions fixed
wd = tempfile.mkdtemp(prefix="dsph_ground_")
out = run(base_input("sine x 1.0 3.0 0.0", dt) + "run 100\n" + REPORT, cwd=wd)
at = ground_atoms(wd)
shutil.rmtree(wd, ignore_errors=True)
check(abs(at["uymax"]) < 1e-13 and abs(at["uymin"]) < 1e-13 and at["vymax"] == 0.0
      and at["vymin"] == 0.0, "sine x only: the ground does not move in y")


# --------------------------------------------------------------------------
# 3. El Centro through the fix vs an independent integration in Python
# --------------------------------------------------------------------------

def read_at2(path):
    with open(path) as f:
        lines = f.read().splitlines()
    m = re.search(r"NPTS=\s*(\d+),\s*DT=\s*([0-9.Ee+-]+)", lines[3])
    npts, h = int(m.group(1)), float(m.group(2))
    vals = [float(t) for line in lines[4:] for t in line.split()]
    assert len(vals) == npts
    return h, [G0 * v for v in vals]


if not os.path.exists(ELCENTRO):
    fail("El Centro record not found at {}".format(ELCENTRO))
h, acc = read_at2(ELCENTRO)
# velocity: trapezoid of the samples (exact for linearly interpolated a)
vel = [0.0]
for i in range(len(acc) - 1):
    vel.append(vel[-1] + 0.5 * h * (acc[i] + acc[i + 1]))
# displacement: (a) trapezoid of the trapezoid velocity, (b) exact integral
# of the piecewise-quadratic velocity (what a linear-in-time a gives)
disp_trap, disp = [0.0], [0.0]
for i in range(len(acc) - 1):
    disp_trap.append(disp_trap[-1] + 0.5 * h * (vel[i] + vel[i + 1]))
    disp.append(disp[-1] + h * vel[i] + h * h * (2.0 * acc[i] + acc[i + 1]) / 6.0)


def elcentro_at(t):
    i = min(int(math.floor(t / h + 1e-9)), len(acc) - 2)
    tau = t - i * h
    s = (acc[i + 1] - acc[i]) / h
    a = acc[i] + s * tau
    v = vel[i] + tau * (acc[i] + 0.5 * s * tau)
    u = disp[i] + tau * (vel[i] + tau * (0.5 * acc[i] + s * tau / 6.0))
    return a, v, u


dt_ec, n1 = 0.005, 1000     # t = 5.000 s (a sample), then 5.005 s (mid-segment)
inp = base_input("file {} format at2".format(ELCENTRO), dt_ec) + \
    "run {}\n".format(n1) + report("a") + "run 1\n" + report("b")
wd = tempfile.mkdtemp(prefix="dsph_ground_")
out = run(inp, cwd=wd)
rows = parse_kv(out, "GROUND")
atoms = [ground_atoms(wd, "a"), ground_atoms(wd, "b")]
shutil.rmtree(wd, ignore_errors=True)
check("1559 samples" in out, "the fix reports 1559 samples of El Centro")
for g, at in zip(rows, atoms):
    t = g["t"]
    a, v, u = elcentro_at(t)
    check(abs(g["vx"] - v) < 1e-10 * 0.4 + 1e-13,
          "El Centro t = {:.4f} s: v_g = {:.12g} m/s, Python trapezoid {:.12g} m/s"
          .format(t, g["vx"], v), out)
    check(abs(g["ux"] - u) < 1e-10 * 0.2 + 1e-13,
          "El Centro t = {:.4f} s: u_g = {:.12g} m, Python exact integral {:.12g} m"
          .format(t, g["ux"], u), out)
    check(abs(g["ax"] - a) < 1e-10 * 3.0,
          "El Centro t = {:.4f} s: a_g = {:.9g} m/s^2 = interpolated record {:.9g}"
          .format(t, g["ax"], a), out)
    check(abs(at["uxmax"] - u) < 1e-12 and abs(at["uxmin"] - u) < 1e-12,
          "El Centro t = {:.4f} s: every ground particle is displaced by u_g".format(t), out)
    check(g["vy"] == 0.0 and g["uy"] == 0.0, "El Centro drives x only (default map)")
# the double trapezoid differs from the exact displacement by h^2/12 (a(t) - a(0))
i5 = int(round(5.0 / h))
bound = h * h / 12.0 * abs(acc[i5] - acc[0]) * (1.0 + 1e-6) + 1e-15
check(abs(disp_trap[i5] - rows[0]["ux"]) <= bound,
      "El Centro t = 5 s: double trapezoid {:.9g} m within h^2/12 |a(t)-a(0)| = {:.2e} m of the fix"
      .format(disp_trap[i5], bound))
print("ELCENTRO t=5.0 v={:.9g} u={:.9g} u_trap={:.9g}".format(vel[i5], disp[i5], disp_trap[i5]))

# scale and map: 2x the record drives y
out = run(base_input("file {} format at2 scale 2.0 map y".format(ELCENTRO), dt_ec) +
          "run 200\n" + REPORT)
g = parse_kv(out, "GROUND")[-1]
a, v, u = elcentro_at(g["t"])
check(abs(g["vy"] - 2.0 * v) < 1e-12 and abs(g["uy"] - 2.0 * u) < 1e-12 and g["vx"] == 0.0,
      "scale 2 map y: v_y = {:.9g} = 2 x {:.9g}".format(g["vy"], v), out)

# linear baseline: the corrected record ends at rest where it started
out = run(base_input("file {} format at2 baseline linear".format(ELCENTRO), dt_ec) + "run 0\n")
m = re.search(r"end v (\S+) m/s, u (\S+) m", out)
check(m and abs(float(m.group(1))) < 1e-10 and abs(float(m.group(2))) < 1e-9,
      "baseline linear: end velocity {} m/s and displacement {} m vanish".format(
          m.group(1) if m else "?", m.group(2) if m else "?"), out)
m = re.search(r"end v (\S+) m/s, u (\S+) m", run(base_input(
    "file {} format at2".format(ELCENTRO), dt_ec) + "run 0\n"))
check(m and abs(float(m.group(1)) - vel[-1]) < 1e-5 * abs(vel[-1])
      and abs(float(m.group(2)) - disp[-1]) < 1e-5 * abs(disp[-1]),
      "baseline none: end velocity {} m/s, displacement {} m as in Python ({:.6g}, {:.6g})"
      .format(m.group(1), m.group(2), vel[-1], disp[-1]))

# two-column file, time not starting at 0: at rest before the record
tmp = tempfile.mkdtemp(prefix="dsph_ground_")
with open(os.path.join(tmp, "two.txt"), "w") as f:
    f.write("# a test record\n0.1 1.0 -2.0\n0.2 3.0 0.5\n0.3 -1.0 1.0\n")
out = run(base_input("file two.txt map x y", 0.005) + "run 50\n" + REPORT, cwd=tmp)
g = parse_kv(out, "GROUND")[-1]
# t = 0.25: exact integral of the piecewise linear a from t = 0.1
def col_at(t, ts, a):
    v = u = 0.0
    for i in range(len(ts) - 1):
        h_ = ts[i + 1] - ts[i]
        s = (a[i + 1] - a[i]) / h_
        tau = min(max(t - ts[i], 0.0), h_)
        u += tau * (v + tau * (0.5 * a[i] + s * tau / 6.0))
        v += tau * (a[i] + 0.5 * s * tau)
    return v, u
vx, ux = col_at(0.25, [0.1, 0.2, 0.3], [1.0, 3.0, -1.0])
vy, uy = col_at(0.25, [0.1, 0.2, 0.3], [-2.0, 0.5, 1.0])
check(abs(g["vx"] - vx) < 1e-12 and abs(g["ux"] - ux) < 1e-12 and abs(g["vy"] - vy) < 1e-12
      and abs(g["uy"] - uy) < 1e-12,
      "columns t a_x a_y, map x y: v = ({:.9g}, {:.9g}), u = ({:.9g}, {:.9g}) at t = 0.25 s"
      .format(g["vx"], g["vy"], g["ux"], g["uy"]), out)


# --------------------------------------------------------------------------
# 4. restart
# --------------------------------------------------------------------------

fix_args = "sine x 0.5 3.0 0.2 y 0.3 5.0 0.0"
full = run(base_input(fix_args, 0.002) + "run 200\n" + report("full"), cwd=tmp)
run(base_input(fix_args, 0.002) + "run 100\nwrite_restart ground.restart\n", cwd=tmp)
cont = run("""
read_restart    ground.restart
pair_style      dsph/solid 1.0 artstress off
pair_coeff      * * {solids} plate
fix             int all dsph/integrate
fix             g ground dsph/ground {fix_args}
neighbor        0.3 bin
neigh_modify    every 1 delay 0 check yes
thermo_style    custom step time f_g f_g[5] f_g[6]
run             100
""".format(solids=SOLIDS, fix_args=fix_args) + report("cont"), cwd=tmp)
gf, gc = parse_kv(full, "GROUND")[-1], parse_kv(cont, "GROUND")[-1]
af, ac = ground_atoms(tmp, "full"), ground_atoms(tmp, "cont")
check(abs(gf["ux"] - gc["ux"]) < 1e-15 and abs(gf["vy"] - gc["vy"]) < 1e-15,
      "restart: ground displacement and velocity continue ({:.12g} vs {:.12g})"
      .format(gc["ux"], gf["ux"]), cont)
check(af["xref"] == ac["xref"] and abs(af["uxmax"] - ac["uxmax"]) < 1e-12
      and abs(af["uymin"] - ac["uymin"]) < 1e-12,
      "restart: reference positions survive the restart", cont)
check(abs(gf["W"] - gc["W"]) <= 1e-9 * abs(gf["W"]),
      "restart: work continues ({:.12g} vs {:.12g} J)".format(gc["W"], gf["W"]), cont)


# --------------------------------------------------------------------------
# 5. errors
# --------------------------------------------------------------------------

AT2_HEAD = "PEER test record\nsecond line\nunits g\n"
bad_files = {
    # name: (content, format, expected pieces of the message)
    "npts.at2": (AT2_HEAD + "NPTS=  5, DT= .0200 SEC\n0.1 0.2 0.3\n0.4\n", "at2",
                 ["npts.at2", "line 4", "NPTS mismatch", "found 4 values"]),
    "extra.at2": (AT2_HEAD + "NPTS=  3, DT= .0200 SEC\n0.1 0.2\n0.3 0.4\n", "at2",
                  ["extra.at2", "line 4", "NPTS mismatch", "first extra value is on line 6"]),
    "word.at2": (AT2_HEAD + "NPTS=  4, DT= .0200 SEC\n0.1 0.2\n0.3 abc\n", "at2",
                 ["word.at2", "line 6", "not a number", "abc"]),
    "header.at2": (AT2_HEAD + "1559 points\n0.1 0.2\n", "at2",
                   ["header.at2", "line 4", "header"]),
    "back.txt": ("0.0 0.1\n0.1 0.2\n0.05 0.3\n", "columns",
                 ["back.txt", "line 3", "time must increase strictly"]),
    "same.txt": ("# t a\n0.0 0.1\n0.1 0.2\n0.1 0.3\n", "columns",
                 ["same.txt", "line 4", "time must increase strictly"]),
    "word.txt": ("0.0 0.1\n0.1 x0.2\n", "columns", ["word.txt", "line 2", "not a number"]),
    "cols.txt": ("0.0 0.1 0.2\n0.1 0.2\n", "columns",
                 ["cols.txt", "line 2", "inconsistent number of columns"]),
    "one.txt": ("0.0 0.1\n", "columns", ["one.txt", "at least 2 samples"]),
}
for name, (content, fmt, pieces) in sorted(bad_files.items()):
    with open(os.path.join(tmp, name), "w") as f:
        f.write(content)
    out = run(base_input("file {} format {}".format(name, fmt), 0.005) + "run 0\n", cwd=tmp,
              expect_fail=True)
    err = "\n".join(l for l in out.splitlines() if l.startswith("ERROR"))
    check(all(p in err for p in pieces),
          "malformed {}: error names {} ({})".format(name, ", ".join(pieces), err.strip()), out)

errors = [
    ("file missing.at2 format at2", ["cannot open", "missing.at2"]),
    ("sine x 1.0 10.0", ["sine component x needs 3 numbers"]),
    ("sine x 1.0 0.0 0.0", ["frequency must be > 0"]),
    ("sine x 1.0 -5.0 0.0", ["frequency must be > 0"]),
    ("sine x 1 10 0 x 1 10 0", ["given twice"]),
    ("sine", ["at least one component"]),
    ("sine z 1.0 10.0 0.0", ["2d"]),
    ("sine x 1.0 10.0 0.0 wiggle 3", ["unknown keyword 'wiggle'"]),
    ("sine x 1.0 10.0 0.0 amplitude jerk", ["amplitude must be acceleration, velocity or displacement"]),
    ("sine x 1.0 10.0 0.0 start later", ["start must be rest or steady"]),
    ("sine x 1.0 10.0 0.0 scale 2", ["keyword scale is not allowed with style sine"]),
    ("file {} format at2 amplitude velocity".format(ELCENTRO), ["not allowed with style file"]),
    ("file {} format at2 map x y".format(ELCENTRO), ["map names 2 direction(s)", "1 acceleration"]),
    ("file {} format at2 map".format(ELCENTRO), ["map needs 1 to 3 directions"]),
    ("file {} format at2 baseline quadratic".format(ELCENTRO), ["baseline must be none or linear"]),
    ("file {} format peer".format(ELCENTRO), ["format must be at2 or columns"]),
    ("wiggle x 1 10 0", ["unknown style 'wiggle'"]),
]
for args, pieces in errors:
    out = run(base_input(args, 0.005) + "run 0\n", cwd=tmp, expect_fail=True)
    err = "\n".join(l for l in out.splitlines() if l.startswith("ERROR"))
    check(all(p in err for p in pieces), "'{}': {}".format(args, err.strip()), out)

# order: dsph/integrate leaves the ground's particles to dsph/ground (one
# writer of x, v and v_eval each), so defining the ground first gives the
# same run to the last digit
after = base_input("sine x 1 10 0", 0.005)
before = after.replace(
    "fix             int all dsph/integrate\nfix             g ground dsph/ground sine x 1 10 0\n",
    "fix             g ground dsph/ground sine x 1 10 0\nfix             int all dsph/integrate\n")
check(before != after, "the input with the ground first differs from the usual one")
order = "thermo 20\nthermo_style custom step f_g ke pe c_thermo_press\nthermo_modify format float %.15g\n"
runs = [thermo(run(inp + order + "run 200\n", cwd=tmp))[-1] for inp in (after, before)]
check(len(runs[0]) == 11 and runs[0] == runs[1],
      "ground defined before or after dsph/integrate: identical thermo over 200 steps "
      "({} rows)".format(len(runs[0])), "{}\n{}".format(runs[0][-1:], runs[1][-1:]))

# an empty group only warns
inp = base_input("sine x 1 10 0", 0.005).replace("group           ground region gr",
                                                 "group           ground empty")
out = run(inp + "run 10\n", cwd=tmp)
check("WARNING: Fix dsph/ground g: group ground has no atoms" in out, "empty group warns", out)

shutil.rmtree(tmp, ignore_errors=True)
