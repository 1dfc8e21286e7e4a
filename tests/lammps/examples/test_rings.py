"""Colliding rubber rings (SPEC section 7, Monaghan 2000; Gray et al. 2001):
with artificial stress the rings bounce back intact, without it the tensile
instability shows. Runs examples/rings/in.rings twice at dx = 2 mm (about
1100 particles, 0.05 s: collision and rebound) and checks that the detector
separates the two runs.

Detector (printed by in.rings as 'VERIFY rings_instability measured=...'):
the largest fraction, over the run, of particles that have another particle
closer than dx/2. Elastic compression cannot bring a pair that close (it
would need rho > 2 rho0), so such particles have clumped.
Threshold: 0.01 (1 % of the particles). With artificial stress the run must
stay below it (measured 0 here), without it must exceed it (measured ~0.13).
"""

import os
import time
from lmprun import run, verify_lines, check, SOURCE_DIR

THRESHOLD = 0.01
inp = os.path.join(SOURCE_DIR, "examples", "rings", "in.rings")
pot = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
common = {"dx": 0.002, "tend": 0.05, "threshold": THRESHOLD, "writedata": "no", "pot": pot}

res = {}
t0 = time.time()
for tag, art in (("art", "0.3 4"), ("noart", "off")):
    out = run(inp, variables=dict(common, art=art))
    v = verify_lines(out).get("rings_instability")
    check(v is not None, "{}: in.rings printed VERIFY rings_instability".format(tag), out)
    print("{}: {}".format(tag, " ".join("{}={}".format(k, x) for k, x in v.items())))
    res[tag] = v
print("both runs: {:.1f} s".format(time.time() - t0))

a, n = res["art"], res["noart"]
check(a["art"] == 0.3 and n["art"] == "off", "runs are with (eps 0.3) and without artificial stress")
check(a["natoms"] == n["natoms"] and a["natoms"] > 1000,
      "same rings in both runs ({:.0f} particles)".format(a["natoms"]))

# the detector separates the runs
check(a["measured"] < THRESHOLD,
      "with artificial stress: clumped fraction {:.4f} < {} (intact)".format(a["measured"], THRESHOLD))
check(n["measured"] > THRESHOLD,
      "without artificial stress: clumped fraction {:.4f} > {} (instability detected)".format(
          n["measured"], THRESHOLD))
check(a["unstable"] == 0 and n["unstable"] == 1, "in.rings' own verdict agrees (unstable 0 / 1)")

# consistent with the other signs: smallest pair distance and the rebound
check(a["min_dist_dx"] > 0.5 and n["min_dist_dx"] < 0.25,
      "smallest pair distance / dx: {:.3f} with, {:.3f} without artificial stress".format(
          a["min_dist_dx"], n["min_dist_dx"]))
check(a["restitution"] > 0.5,
      "with artificial stress the rings bounce back (restitution {:.3f} > 0.5)".format(
          a["restitution"]))
# at most a stray pair of first-contact particles may stay behind (dx = 1 mm leaves one)
check(a["contacts"] <= 2,
      "with artificial stress the rings have separated at the end ({:.0f} ring1-ring2 pairs "
      "within 2h, <= 2)".format(a["contacts"]))
check(n["restitution"] < 0.3,
      "without artificial stress the rings do not rebound (restitution {:.3f} < 0.3)".format(
          n["restitution"]))
