"""dsph_analysis.koyna_odds, the failure odds over flaw seeds, on a small fast
Koyna scene (dx 2 m, 0.05 s settling, 0.15 s shaking) with 3 seeds:

- the detachment number on synthetic lattices: intact, cut by a row of
  fully damaged particles, the same row with one intact gap, and cut along
  a diagonal (a crack one particle wide that 8-neighbour links would jump);
- the script's statistics against the seeds' own time series, read here
  independently: the mean first-damage time and end damage fraction (to
  1e-12), their standard deviation and 95 % interval (Student t, 2 degrees
  of freedom: 4.303 s / sqrt(3)), the detached count and its Wilson
  interval, the deterministic run's percentile;
- a second 'run' keeps every finished seed (restartable)."""

import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

from lmprun import check, fail, LMP

from dsph_analysis import koyna_odds

# 1. detachment on a 20 x 30 lattice at dx = 1
gx, gy = np.meshgrid(np.arange(20.0), np.arange(30.0))
x, y = gx.ravel(), gy.ravel()
D = np.zeros_like(x)
check(not koyna_odds.detached(x, y, D, 1.0), "intact lattice: attached")
cut = D.copy()
cut[y == 15] = 1.0
check(koyna_odds.detached(x, y, cut, 1.0), "a row of D = 1 across: detached")
gap = cut.copy()
gap[(y == 15) & (x == 7)] = 0.5
check(not koyna_odds.detached(x, y, gap, 1.0), "the same row with one particle at D = 0.5: attached")
diag = D.copy()
diag[np.abs((y - 5) - x) < 0.5] = 1.0    # y = x + 5: from the left edge to the right edge
check(koyna_odds.detached(x, y, diag, 1.0), "a diagonal line of D = 1 across: detached")

# 2. the script on 3 seeds and the deterministic run
out = tempfile.mkdtemp(prefix="dsph_odds_")
scene = ["--var", "dx", "2.0", "--var", "tend", "0.15", "--var", "tsettle", "0.05"]
ODDS = "dsph_analysis.koyna_odds"   # run as python3 -m, PYTHONPATH from ctest
lmp = os.path.abspath(LMP)
for seeds in ("1-3", "off"):
    p = subprocess.run([sys.executable, "-m", ODDS, "run", "--seeds", seeds, "--jobs", "2", "--outdir", out,
                        "--lmp", lmp] + scene, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=600)
    if p.returncode != 0:
        fail("koyna_odds run --seeds {} failed".format(seeds), p.stdout)
p = subprocess.run([sys.executable, "-m", ODDS, "report", "--outdir", out, "--json", os.path.join(out, "s.json")],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
if p.returncode != 0:
    fail("koyna_odds report failed", p.stdout)
with open(os.path.join(out, "s.json")) as f:
    st = json.load(f)


def own(d):
    """first damage time and end damage fraction from the run's series"""
    s = np.loadtxt(os.path.join(out, d, "k_series.dat"), ndmin=2)
    hit = np.nonzero(s[:, 1] > 0)[0]
    return (s[hit[0], 0] if len(hit) else float("nan")), s[-1, 1]


seeds = [own("seed_{}".format(k)) for k in (1, 2, 3)]
det = own("deterministic")
check(all(np.isfinite(t) for t, _ in seeds), "all 3 seeds damage within 0.15 s: {}".format(seeds))
for k, name in ((0, "first_damage_t"), (1, "dfrac_end")):
    v = np.array([s[k] for s in seeds])
    m, sd = v.mean(), v.std(ddof=1)
    half = 4.303 * sd / math.sqrt(3)
    got = st[name]
    check(got["n"] == 3 and abs(got["mean"] - m) <= 1e-12 * max(abs(m), 1e-30),
          "{}: mean {:.6g} as the seeds' own series ({:.6g})".format(name, got["mean"], m))
    check(abs(got["std"] - sd) <= 1e-9 * max(sd, 1e-30) + 1e-15,
          "{}: standard deviation {:.4g} ({:.4g})".format(name, got["std"], sd))
    check(abs((got["ci"][1] - got["ci"][0]) / 2 - half) <= 1e-9 * max(half, 1e-30) + 1e-15,
          "{}: 95 % interval half-width {:.4g} = 4.303 s/sqrt(3)".format(name, half))
    pct = np.mean(v < det[k])
    check(abs(st["deterministic_percentile"][name] - pct) < 1e-12,
          "{}: deterministic run {:.4g} above {:.0%} of the seeds".format(name, det[k], pct))
n_det = st["detached"]["count"]
w = koyna_odds.wilson(n_det, 3)
check(st["detached"]["n"] == 3 and st["detached"]["ci"] == w,
      "detached in {} of 3, Wilson interval {:.3f}-{:.3f}".format(n_det, w[0], w[1]))
# Wilson at 0 of 3: upper bound z^2/(n + z^2)
check(abs(koyna_odds.wilson(0, 3)[1] - 1.96 ** 2 / (3 + 1.96 ** 2)) < 1e-12,
      "Wilson 0 of 3: upper bound z^2/(n + z^2) = {:.4f}".format(1.96 ** 2 / (3 + 1.96 ** 2)))

# 3. restartable
p = subprocess.run([sys.executable, "-m", ODDS, "run", "--seeds", "1-3", "--outdir", out, "--lmp", lmp] + scene,
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
check(p.returncode == 0 and p.stdout.count(": kept") == 3, "a second run keeps the 3 finished seeds", p.stdout)
