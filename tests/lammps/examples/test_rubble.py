"""Broken material (examples/rubble, examples/notch; doc/validation/damage.md):
- the closed-system collision of two blocks conserves momentum to round-off,
  and with damage_stress degrade its energy books close (KE + elastic +
  viscous + fracture + friction constant), for rubble and for blocks that
  crack during the run; the principal model's books do not close;
- a fully damaged block sheared back and forth stays inside the friction cone
  with degrade (bounded stress), while with principal its stress grows;
- the damage of a pulled notched bar converges in dt, the damage law acting
  at every step (no cap).
Tolerances are 2-5x the errors measured when the test was written."""

import os

from lmprun import run, verify_lines, check, SOURCE_DIR

RUBBLE = os.path.join(SOURCE_DIR, "examples", "rubble")
POT = os.path.join(SOURCE_DIR, "potentials", "koyna.dsph")


def example(name, **variables):
    v = {"pot": POT}
    v.update(variables)
    return verify_lines(run(os.path.join(RUBBLE, name), variables=v))


# ---- collision of rubble (D = 1 from the start) ---------------------------
c = example("in.collide", model="degrade")["rubble_collide"]
# measured -8.5e-4 at cfl 0.3 and -8.6e-4 at cfl 0.1
check(abs(c["resid_over_KE0"]) < 3e-3,
      "rubble collision, degrade: energy residual {:.2e} of the initial KE (< 3e-3)".format(
          c["resid_over_KE0"]))
check(c["fric"] > 0.01 and c["visc"] > 0.05,
      "  friction {:.3f} and viscosity {:.3f} of the KE dissipated".format(c["fric"], c["visc"]))
check(c["px_over_p"] < 1e-13 and c["py_over_p"] < 1e-13,
      "  momentum conserved: |p_x|, |p_y| = {:.1e}, {:.1e} of one block's (< 1e-13)".format(
          c["px_over_p"], c["py_over_p"]))

# with the adjoint velocity gradient (weights m_j/rho_i) the stress power
# is exactly the work of the forces also where neighbouring densities differ
# (compacted rubble): measured -2.7e-6 (plain: -8.5e-4)
ca = example("in.collide", model="degrade", vgrad="adjoint")["rubble_collide"]
check(abs(ca["resid_over_KE0"]) < 1e-5 and abs(ca["resid_over_KE0"]) < 0.1 * abs(c["resid_over_KE0"]),
      "rubble collision, degrade, vgrad adjoint: energy residual {:.2e} of the initial KE (< 1e-5, and < 0.1 x "
      "plain's)".format(ca["resid_over_KE0"]))

# ---- intact blocks that crack on impact and rebound -----------------------
f = example("in.collide", model="degrade", D0=0.0, v=100, tend=0.03)["rubble_collide"]
check(f["damage"] > 0.1 and f["frac"] > 0.05,
      "cracking collision: damage fraction {:.3f}, fracture {:.3f} of the KE".format(f["damage"], f["frac"]))
# measured +7.0e-3 at cfl 0.3, +6.3e-3 at cfl 0.1
check(abs(f["resid_over_KE0"]) < 2e-2,
      "  degrade: energy residual {:.2e} of the initial KE (< 2e-2)".format(f["resid_over_KE0"]))
check(f["px_over_p"] < 1e-13, "  momentum conserved ({:.1e})".format(f["px_over_p"]))
p = example("in.collide", model="principal", D0=0.0, v=100, tend=0.03)["rubble_collide"]
# measured -5.5e-2 (principal) against 7.0e-3 (degrade): the principal
# model's elastic energy is not the potential of the stress it acts with
check(abs(p["resid_over_KE0"]) > 3 * abs(f["resid_over_KE0"]),
      "  principal: residual {:.2e}, more than 3x degrade's (its energy is not the potential of "
      "its stress)".format(p["resid_over_KE0"]))
check(p["px_over_p"] < 1e-13, "  principal: momentum conserved ({:.1e})".format(p["px_over_p"]))

# ---- broken block sheared for 4 periods ------------------------------------
sd = example("in.shear", model="degrade")["rubble_shear"]
check(sd["cone_excess_max"] <= 1e-6 * sd["p_max"],
      "sheared rubble, degrade: von Mises <= sqrt(3) mu P everywhere, at every step (excess {:.1e} Pa, "
      "pressure up to {:.3g} Pa)".format(sd["cone_excess_max"], sd["p_max"]))
# measured 1.042
check(sd["growth"] < 1.15, "  largest von Mises in the 4th period / 1st: {:.3f} (< 1.15): bounded".format(
    sd["growth"]))
sp = example("in.shear", model="principal")["rubble_shear"]
# measured: 2.13 GPa in the first period, 3.12 GPa in the 4th (x 1.47)
check(sp["growth"] > 1.2 and sp["vm_max_last"] > 10 * sd["vm_max_last"],
      "  principal: {:.3g} Pa in the 4th period, x {:.3f} since the 1st, {:.0f}x degrade's".format(
          sp["vm_max_last"], sp["growth"], sp["vm_max_last"] / sd["vm_max_last"]))

# ---- dt convergence of the damage of a pulled notched bar ------------------
NOTCH = os.path.join(SOURCE_DIR, "examples", "notch", "in.notch")
pot_notch = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
frac = {}
for cfl in (0.27, 0.135, 0.0675):
    out = run(NOTCH, variables={"pot": pot_notch, "cfl": cfl})
    line = [l for l in out.splitlines() if l.startswith("NOTCH end:")][0]
    frac[cfl] = float(line.split("damage fraction ")[1].split(",")[0])
    capped = int(float(line.split("damage-capped particle-steps ")[1].split()[0]))
    check(capped == 0, "notch at cfl {}: the damage law acts at every step (0 capped particle-steps)".format(cfl))
ref = frac[0.0675]
e1, e2 = abs(frac[0.27] - ref) / ref, abs(frac[0.135] - ref) / ref
# measured (degrade, the default) 0.1223 / 0.1287 / 0.1292: 5.3 % and
# 0.39 % from the finest, the error falling 14x for 2x the step
check(e2 < 0.01 and e2 < 0.25 * e1,
      "notch damage fraction {:.4f} / {:.4f} / {:.4f} at cfl 0.27 / 0.135 / 0.0675: {:.2%}, {:.2%} from the "
      "finest (< 1 % at cfl 0.135, and falling more than 4x per halving)".format(frac[0.27], frac[0.135], ref,
                                                                                e1, e2))
