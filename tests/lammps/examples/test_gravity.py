"""A concrete column at rest under gravity (examples/gravity/in.gravity):
plane strain, periodic in x (laterally confined), 100 m on a held support,
concrete with its Grady-Kipp k, m from potentials/koyna.dsph (read here).
The interior (more than 2h from the support and the top) must carry
sigma_yy = -rho0 g (y_top - y) and sigma_xx = nu/(1 - nu) sigma_yy, with no
damage.

Measured, settled from rest with damping (then free for one period of the
fundamental mode): fitted slope d sigma_yy/dy 6.2e-4 from rho0 g, height of
zero stress 1.7e-4 H from the top, largest particle error 1.29e-2 rho0 g H
(an odd-even row mode of +-1.2 % of the local stress, see in.gravity),
sigma_xx/sigma_yy 3.7e-5; started from the lithostatic state: 1.3e-5,
1.9e-6 H, 9.2e-5 rho0 g H, 6e-8. Checked at about 1.5 times these (the
ratio from the lithostatic start at 1e-6). D = 0 and the largest
principal stress is compressive in both."""

import os

from lmprun import run, verify_lines, check, fail, example_copy, SOURCE_DIR
from dsph_inputs import material

EX = example_copy("gravity")    # in.gravity runs in a temporary copy
KOYNA = os.path.join(SOURCE_DIR, "potentials", "koyna.dsph")
conc = material("concrete", KOYNA)
with open(KOYNA) as f:
    nwords = {l.split()[0]: len(l.split("#")[0].split()) for l in f if l.strip() and not l.startswith("#")}
check(nwords["concrete"] >= 6, "concrete of koyna.dsph has Weibull k, m (damageable)")
G0 = 9.81
rhog = conc["rho0"] * G0
nu = (3 * conc["K"] - 2 * conc["G"]) / (2 * (3 * conc["K"] + conc["G"]))
ratio = nu / (1 - nu)
print("rho0 g = {:.8g} Pa/m, nu = {:.6f}, nu/(1-nu) = {:.6f}".format(rhog, nu, ratio))

TOL = {"rest": {"slope": 1e-3, "top": 3e-4, "field": 2e-2, "ratio": 6e-5},
       "lithostatic": {"slope": 3e-5, "top": 1e-5, "field": 1.5e-4, "ratio": 1e-6}}

for start, tol in TOL.items():
    out = run(os.path.join(EX, "in.gravity"), cwd=EX, variables={"start": start})
    v = verify_lines(out)
    if len(v) != 5:
        fail("expected 5 VERIFY lines from in.gravity", out)
    d = v["gravity_damage"]
    check((d["rho0"], d["K"], d["G"], d["g"]) == (conc["rho0"], conc["K"], conc["G"], G0),
          "{}: the input's constants are the materials file's concrete".format(start))
    H = d["H"]
    slope = v["gravity_slope"]["measured"]
    err = abs(slope - rhog) / rhog
    check(err < tol["slope"], "{}: d sigma_yy/dy {:.8g} vs rho0 g = {:.8g} Pa/m: {:.2e} < {}".format(
        start, slope, rhog, err, tol["slope"]))
    top = v["gravity_top"]
    err = top["rel_error"]    # printed with more digits than the heights
    check(abs(top["expected"] - H) < 0.01 and abs(top["measured"] - top["expected"]) / H <= err + 1e-6
          and err < tol["top"], "{}: sigma_yy = 0 at y = {:.6g} m vs the top {:.6g} m: {:.2e} H < {}".format(
        start, top["measured"], top["expected"], err, tol["top"]))
    fld = v["gravity_sigma_yy_field"]["measured"]
    check(fld < tol["field"], "{}: every interior particle within {:.2e} rho0 g H of -rho0 g (y_top - y) "
          "(< {})".format(start, fld, tol["field"]))
    r = v["gravity_ratio"]
    check(abs(r["nu"] - nu) < 1e-6 * nu, "{}: the input's nu {:.6g} is (3K - 2G)/(2(3K + G))".format(start, r["nu"]))
    check(abs(r["measured"] - ratio) / ratio < tol["ratio"] and r["rel_error"] < tol["ratio"],
          "{}: sigma_xx/sigma_yy {:.6g} vs nu/(1-nu) = {:.6g}, largest particle error {:.2e} < {}".format(
              start, r["measured"], ratio, r["rel_error"], tol["ratio"]))
    check(d["measured"] == 0.0 and d["eps_ratio_max"] < 0.0 and d["sigma_max"] < 0.0,
          "{}: no damage; largest eps_eff/eps_min {:.3g} and principal stress {:.4g} Pa are compressive"
          .format(start, d["eps_ratio_max"], d["sigma_max"]))
    check(d["vmax"] < 1e-4, "{}: at rest, max |v| {:.2g} m/s < 1e-4".format(start, d["vmax"]))
