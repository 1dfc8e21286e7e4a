"""The Koyna scene with absorbing sides (examples/koyna/koyna.in -var sides
absorb): an elastic dam (-var damage off) on a 90 m base, 0.05 s settled,
0.2 s shaken, one rank.

Checks:
- the two side columns of the base carry the dashpots: one particle per
  row of the 16 m base on each side (16 + 16), the ground layer only under
  the base (90 x 3 particles);
- the energy balance of koyna.in, with the energy the sides absorb booked:
  work by the ground = dE + viscous + fracture + absorbed + residual, the
  residual within 0.2 % of the work (measured 2.3e-4). The absorbed
  energy must be a sizeable share of the books (> 5 % of the work;
  measured 10 %), or the check could not tell a balance without it from
  one with it;
- what the dashpots dissipate, E_abs + W_ref (fix dsph/absorb's vector
  element 2), is >= 0;
- a wrong value of `sides`, and `sides absorb` with a rigid base, stop
  with koyna.in's message."""

import os
import re
import tempfile

from lmprun import run, check, fail, SOURCE_DIR

EXAMPLE = os.path.join(SOURCE_DIR, "examples", "koyna", "koyna.in")
POT = os.path.join(SOURCE_DIR, "potentials", "koyna.dsph")
VARS = {"pot": POT, "tend": 0.2, "tsettle": 0.05, "img_every": 0, "tag": "k", "sides": "absorb",
        "base_w": 90, "damage": "off"}

tmp = tempfile.mkdtemp(prefix="dsph_koyna_absorb_")
script = open(EXAMPLE).read() + '''
print "ABSORB sides $(count(sidel)) $(count(sider)) ground $(count(ground)) dissipated $(f_absl[2]+f_absr[2]:%.10g)"
'''
inp = os.path.join(tmp, "in.koyna_absorb")
with open(inp, "w") as f:
    f.write(script)
out = run(inp, np=1, cwd=tmp, variables=VARS)

m = re.search(r"^ABSORB sides (\d+) (\d+) ground (\d+) dissipated (\S+)", out, re.M)
if not m:
    fail("no ABSORB line", out)
nl, nr, ng, diss = int(m.group(1)), int(m.group(2)), int(m.group(3)), float(m.group(4))
check(nl == 16 and nr == 16, "dashpots on the side columns: {} + {} particles (16 + 16)".format(nl, nr))
check(ng == 90 * 3, "ground layer only under the base: {} particles (270)".format(ng))

b = re.search(r"^KOYNA balance: W_ground (\S+) J = dE (\S+) \+ viscous (\S+) \+ fracture (\S+) \+ "
              r"absorbed (\S+) \+ residual (\S+) J", out, re.M)
if not b:
    fail("no KOYNA balance line", out)
W, dE, visc, frac, absorbed, resid = (float(b.group(k)) for k in range(1, 7))
check(abs(absorbed) > 0.05 * abs(W), "the sides absorb {:.3g} J of {:.3g} J ground work (> 5 %)".format(absorbed, W))
check(abs(W - (dE + visc + frac + absorbed + resid)) <= 1e-5 * abs(W), "the balance line adds up")
check(abs(resid) < 2e-3 * abs(W),
      "balance with absorbing sides: residual {:.3g} J = {:.2e} of the ground work (< 2e-3)".format(resid, resid / W))
check(diss >= 0.0, "the dashpots dissipate {:.4g} J >= 0".format(diss))

for bad, msg in (({"sides": "open"}, "sides must be ground or absorb"),
                 ({"base": "rigid"}, "sides absorb needs base elastic")):
    o = run(EXAMPLE, np=1, cwd=tmp, expect_fail=True, variables=dict(VARS, **bad))
    check(msg in o, "koyna.in -var {}: '{}'".format(" ".join("{} {}".format(*kv) for kv in bad.items()), msg), o)
print("PASS")
