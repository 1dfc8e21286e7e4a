"""Bonded concrete-basalt interface, no pair exclusion (examples/interface).

1. in.interface: a P-wave pulse from concrete into basalt. Reflection and
   transmission against the impedance ratios, Z = rho0 c_L from
   potentials/koyna.dsph (read here): in stress R = (Z2 - Z1)/(Z2 + Z1),
   T = 2 Z2/(Z2 + Z1); in velocity -R and 2 Z1/(Z1 + Z2). Measured at
   dx = 1 cm (pulse half-width 15 dx): R 1.9e-2 (stress) and 2.3e-2
   (velocity) relative error, T 1.5e-3 and 1.1e-3, incident sigma/v = Z1 to
   6e-5; checked at about 1.5 times these. The R error is a kernel-wide
   interface and falls with resolution: 3.5e-2, 1.9e-2, 1.2e-2 (stress) at
   dx = 2, 1, 0.5 cm with the same pulse.
2. in.press: a concrete block on basalt pressed and sheared (about 12 MPa
   shear, 42 MPa compression). The layers never come closer than 0.99995 dx
   (required > 0.5 dx), no damage, at rest at the end (|v| 4.5e-5 and
   1.4e-3 m/s at 12 and 24 rows, < 5e-3 required); traction continuity
   measured 1.1e-3 (shear) and 6e-5 (normal); Hooke's law of each layer with
   its own measured strain 5.7e-3 to 1.8e-2; the two-layer stack formula
   6.5e-2 at 12 + 12 rows and 2.9e-2 at 24 + 24 (the held and driven rows
   strain too, see in.press); checked at about 1.5 times these, and the
   stack error must halve with the height."""

import os

from lmprun import run, verify_lines, check, fail, example_copy, SOURCE_DIR
from dsph_inputs import material

EX = example_copy("interface")    # the inputs run in a temporary copy
KOYNA = os.path.join(SOURCE_DIR, "potentials", "koyna.dsph")
conc = material("concrete_elastic", KOYNA)
bas = material("basalt", KOYNA)

# the damage-resistant concrete is koyna's concrete without k and m
with open(KOYNA) as f:
    words = {l.split()[0]: l.split() for l in f if l.strip() and not l.startswith("#")}
check(len(words["concrete_elastic"]) == 4 and len(words["concrete"]) > 5,
      "concrete_elastic has no k, m (damage-resistant); concrete has them")
ref = material("concrete", KOYNA)
check(all(conc[k] == ref[k] for k in ("rho0", "K", "G")),
      "concrete_elastic has concrete's rho0, K, G ({:g}, {:g}, {:g})".format(conc["rho0"], conc["K"], conc["G"]))


def check_constants(v, what):
    typed = (v["rho1"], v["K1"], v["G1"], v["rho2"], v["K2"], v["G2"])
    filed = (conc["rho0"], conc["K"], conc["G"], bas["rho0"], bas["K"], bas["G"])
    check(typed == filed, "{}: the constants the input types are the materials file's {}".format(what, filed))


Z1, Z2 = conc["rho0"] * conc["cL"], bas["rho0"] * bas["cL"]
R = (Z2 - Z1) / (Z2 + Z1)
theory = {"interface_R_stress": R, "interface_T_stress": 2 * Z2 / (Z2 + Z1),
          "interface_R_velocity": -R, "interface_T_velocity": 2 * Z1 / (Z1 + Z2),
          "interface_incident_impedance": Z1}
print("Z1 = {:.6g}, Z2 = {:.6g}, R = {:.6f}, T = {:.6f}".format(Z1, Z2, R, 1 + R))


def wave(dx, w):
    out = run(os.path.join(EX, "in.interface"), cwd=EX, variables={"dx": dx, "w": w})
    v = verify_lines(out)
    if len(v) != 5:
        fail("expected 5 VERIFY lines from in.interface", out)
    return v


# ---- 1. P-wave -------------------------------------------------------------
TOL = {"interface_R_stress": 3e-2, "interface_T_stress": 2.5e-3, "interface_R_velocity": 3.5e-2,
       "interface_T_velocity": 2e-3, "interface_incident_impedance": 1e-4}
v = wave(0.01, 15)
check_constants(v["interface_T_velocity"], "in.interface")
for name, tol in TOL.items():
    err = abs(v[name]["measured"] - theory[name]) / abs(theory[name])
    check(err < tol, "{}: {:.6g} vs theory {:.6g} from the file: rel. error {:.2e} < {}".format(
        name, v[name]["measured"], theory[name], err, tol))
errs = {}
for dx, w in ((0.02, 7.5), (0.01, 15), (0.005, 30)):
    vv = v if dx == 0.01 else wave(dx, w)
    errs[dx] = abs(vv["interface_R_stress"]["measured"] - R) / R
check(errs[0.02] > errs[0.01] > errs[0.005] and errs[0.005] < 1.8e-2,
      "R error falls with resolution: {:.2e}, {:.2e}, {:.2e} at dx = 2, 1, 0.5 cm (last < 1.8e-2)"
      .format(errs[0.02], errs[0.01], errs[0.005]))

# ---- 2. pressed and sheared block ------------------------------------------
DX, U = 0.01, 2.0e-4
M1, M2 = conc["K"] + 4 * conc["G"] / 3, bas["K"] + 4 * bas["G"] / 3
stack_err = {}
for n, stack_tol in ((12, 8e-2), (24, 4e-2)):
    out = run(os.path.join(EX, "in.press"), cwd=EX, variables={"nb": n, "nc": n})
    p = verify_lines(out)
    if len(p) != 9:
        fail("expected 9 VERIFY lines from in.press", out)
    what = "in.press {0} + {0} rows".format(n)
    check_constants(p["press_stack_yy"], what)
    g = p["press_gap"]
    # at rest: below 2.5 % of the ramp's peak speed 2 f U = 0.2 m/s
    check(g["measured"] > 0.5 and g["max_damage"] == 0.0 and g["vmax_end"] < 0.025 * 2 * 500.0 * U,
          "{}: smallest gap between the materials {:.6g} dx > 0.5 dx, no damage, at rest at the end "
          "(|v| <= {:.2g} m/s < 5e-3)".format(what, g["measured"], g["vmax_end"]))
    for name, tol in (("press_traction_xy", 2e-3), ("press_traction_yy", 2e-4)):
        check(p[name]["rel_error"] < tol, "{}: {} concrete {:.6g} vs basalt {:.6g} Pa: {:.2e} < {}".format(
            what, name, p[name]["measured"], p[name]["expected"], p[name]["rel_error"], tol))
    for name in ("press_hooke_xy_concrete", "press_hooke_xy_basalt", "press_hooke_yy_concrete",
                 "press_hooke_yy_basalt"):
        check(p[name]["rel_error"] < 2.5e-2, "{}: {} {:.6g} vs modulus x measured strain {:.6g} Pa: "
              "{:.2e} < 2.5e-2".format(what, name, p[name]["measured"], p[name]["expected"],
                                       p[name]["rel_error"]))
    Hc = Hb = (n - 2.5) * DX
    txy = U / (Hc / conc["G"] + Hb / bas["G"])
    tyy = -U / (Hc / M1 + Hb / M2)
    exy = abs(p["press_stack_xy"]["measured"] - txy) / txy
    eyy = abs(p["press_stack_yy"]["measured"] - tyy) / abs(tyy)
    check(exy < stack_tol and eyy < stack_tol,
          "{}: stack formula sigma_xy {:.6g} vs {:.6g}, sigma_yy {:.6g} vs {:.6g} Pa: {:.2e}, {:.2e} < {}"
          .format(what, p["press_stack_xy"]["measured"], txy, p["press_stack_yy"]["measured"], tyy,
                  exy, eyy, stack_tol))
    stack_err[n] = max(exy, eyy)
check(stack_err[12] > 1.8 * stack_err[24], "stack error halves with the height ({:.2e} -> {:.2e}): an "
      "O(dx) offset at the held rows".format(stack_err[12], stack_err[24]))
