"""Seismic fragility of the Koyna dam: P(failure | PGA) over flaw seeds.

Runs examples/koyna/koyna.in (by default -var scene engineering: concrete
by f_t and G_f, reservoir full, the El Centro 1940 N-S record) at each
peak ground acceleration (-var pga, in g) for each explicit-flaw seed
(-var flaws SEED), spread over the cores and restartable, through
dsph_analysis.koyna_odds. Each run is one realisation of the concrete at
one shaking level; two failure modes are read from the particles' damage
at the end of the run, on the lattice of the first frame's positions:

- neck: a crack through the dam above NECK_BELOW (55 m, 11.5 m below the
  neck at 66.5 m): no chain of particles with D < 0.5 joins the crest (the
  top 3 rows) to the dam below 55 m;
- detached: the crest block has detached: no chain of intact particles
  (D < 0.99) joins the crest to the dam foot (koyna_odds' rule).

Per level: the count, the fraction and its 95 % Wilson interval. The
fragility is the engineering convention's lognormal P(a) = Phi(ln(a/theta)
/ beta), theta the median capacity [g] and beta the log-standard
deviation, fitted by maximum likelihood to the binomial counts (Baker 2015,
Earthquake Spectra 31). Runs share the flaw seeds across levels (common
random numbers), so the curve is smoother than independent draws.

Usage (from the repository root; every run is one LAMMPS process):
  PYTHONPATH=python python3 -m dsph_analysis.koyna_fragility run --pga 0.2,0.35,0.5 --seeds 1-8 --jobs 2 --outdir frag
  PYTHONPATH=python python3 -m dsph_analysis.koyna_fragility report --outdir frag --json frag.json --plot frag.png
--seeds off runs each level without flaws (every particle at f_t: one
run per level, drawn as crosses). --var NAME VALUE is passed to koyna.in
(after the defaults below); the run folders are OUTDIR/pga_A/seed_N (and
OUTDIR/pga_A/deterministic); finished runs are kept (restart by giving
the same command). The dumps are deleted once measured (--keep-dumps keeps
them).
"""

import argparse
import json
import math
import os
import re
import sys
import time
import types

import numpy as np

from . import koyna_metrics, koyna_odds

NECK_BELOW = 55.0
BETA_MIN = 0.02
D_CRACK = 0.5
MODES = ("neck", "detached")
# 2 ms would be the series default; 0.02 s is enough to time a crack here
DEFAULT_VARS = (("scene", "engineering"), ("out_every", 0.02), ("tsettle", 0.4))


def level_dir(outdir, pga):
    return os.path.join(outdir, "pga_{:g}".format(pga))


def wall_time(log):
    """'Total wall time: h:mm:ss' of a LAMMPS log, in seconds"""
    try:
        with open(log) as f:
            m = re.search(r"^Total wall time: (\d+):(\d+):(\d+)", f.read(), re.M)
    except OSError:
        return float("nan")
    return float(3600 * int(m.group(1)) + 60 * int(m.group(2)) + int(m.group(3))) if m else float("nan")


def modes_of_run(d, dx, tag="k"):
    """the two failure modes of the finished run in folder d"""
    frames = list(koyna_metrics.read_dump(koyna_metrics.dump_path(os.path.join(d, tag))))
    first, last = frames[0][1], frames[-1][1]
    dam = first["type"] == 1
    x, y, D = first["x"][dam], first["y"][dam], last["d_dsph_damage"][dam]
    return {"neck": bool(koyna_odds.cut_off(x, y, D, dx, D_CRACK, below=NECK_BELOW)),
            "detached": bool(koyna_odds.cut_off(x, y, D, dx, koyna_odds.D_INTACT))}


def one_run(args, pga, seed):
    d = level_dir(args.outdir, pga)
    res = os.path.join(koyna_odds.run_dir(d, seed), "fragility.json")
    if os.path.exists(res):
        return pga, seed, "kept"
    v = list(DEFAULT_VARS) + list(args.var or []) + [("pga", pga)]
    ns = types.SimpleNamespace(outdir=d, input=args.input, lmp=args.lmp, np=args.np, var=v,
                               remeasure=False)
    t0 = time.time()
    _, status = koyna_odds.one_run(ns, seed)
    wall = time.time() - t0
    if status.startswith("failed"):
        return pga, seed, status
    rd = koyna_odds.run_dir(d, seed)
    with open(os.path.join(rd, "result.json")) as f:
        r = json.load(f)
    dx = float(dict(v).get("dx", 1.0))
    out = {"pga": pga, "seed": seed, "wall_s": wall_time(os.path.join(rd, "log.k")),
           "driver_s": wall}
    out.update(modes_of_run(rd, dx))
    for k in ("first_damage_t", "first_damage_site", "dfrac_end", "detach_t", "t_end"):
        out[k] = r.get(k)
    with open(res + ".new", "w") as f:
        json.dump(out, f, indent=1)
    os.replace(res + ".new", res)
    if not args.keep_dumps:
        for name in os.listdir(rd):
            if name.endswith(".bin") or name.endswith(".dump"):
                os.remove(os.path.join(rd, name))
    return pga, seed, status


def collect(outdir):
    """the finished runs: (flaw seeds, deterministic runs), by level"""
    runs, det = [], []
    for lev in sorted(os.listdir(outdir)):
        if not lev.startswith("pga_"):
            continue
        for name in sorted(os.listdir(os.path.join(outdir, lev))):
            p = os.path.join(outdir, lev, name, "fragility.json")
            if (name.startswith("seed_") or name == "deterministic") and os.path.exists(p):
                with open(p) as f:
                    (runs if name.startswith("seed_") else det).append(json.load(f))
    runs.sort(key=lambda r: (r["pga"], r["seed"]))
    det.sort(key=lambda r: r["pga"])
    return runs, det


def phi(z):
    return 0.5 * math.erfc(-z / math.sqrt(2.0))


def lognormal_fit(a, k, n):
    """maximum-likelihood (theta, beta) of P(a) = Phi(ln(a/theta)/beta) for
    k failures out of n runs at levels a; None when the counts do not bound
    the fit (no failure, or no survivor, at any level)"""
    a, k, n = (np.asarray(v, dtype=float) for v in (a, k, n))
    if k.sum() == 0 or k.sum() == n.sum():
        return None
    la = np.log(a)

    def nll(p):
        lt, lb = p[0], max(p[1], math.log(BETA_MIN))
        pr = np.array([phi((x - lt) / math.exp(lb)) for x in la])
        pr = np.clip(pr, 1e-12, 1.0 - 1e-12)
        return -float(np.sum(k * np.log(pr) + (n - k) * np.log(1.0 - pr)))

    # a coarse grid, then Nelder-Mead from its best point (numpy only)
    best = None
    for lt in np.linspace(la.min() - 1.0, la.max() + 1.0, 41):
        for lb in np.log(np.linspace(BETA_MIN, 1.5, 30)):
            v = nll((lt, lb))
            if best is None or v < best[0]:
                best = (v, lt, lb)
    x = nelder_mead(nll, np.array(best[1:]), 0.1)
    theta, beta = math.exp(x[0]), max(math.exp(x[1]), BETA_MIN)
    # perfectly separated counts (all survive below a level, all fail above)
    # drive beta to 0: the fit is then a step somewhere between two levels,
    # reported as separated, with beta at its floor
    return {"theta": theta, "beta": beta, "nll": nll(x), "separated": bool(beta <= 1.05 * BETA_MIN)}


def nelder_mead(f, x0, step, iters=400):
    pts = [x0] + [x0 + step * e for e in np.eye(len(x0))]
    vals = [f(p) for p in pts]
    for _ in range(iters):
        order = np.argsort(vals)
        pts, vals = [pts[i] for i in order], [vals[i] for i in order]
        c = np.mean(pts[:-1], axis=0)
        xr = c + (c - pts[-1])
        fr = f(xr)
        if fr < vals[0]:
            xe = c + 2.0 * (c - pts[-1])
            fe = f(xe)
            pts[-1], vals[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < vals[-2]:
            pts[-1], vals[-1] = xr, fr
        else:
            xc = c + 0.5 * (pts[-1] - c)
            fc = f(xc)
            if fc < vals[-1]:
                pts[-1], vals[-1] = xc, fc
            else:
                pts = [pts[0] + 0.5 * (p - pts[0]) for p in pts]
                vals = [f(p) for p in pts]
        if max(vals) - min(vals) < 1e-10:
            break
    return pts[int(np.argmin(vals))]


def statistics(runs, det=()):
    levels = sorted(set(r["pga"] for r in runs))
    out = {"levels": [], "fits": {}}
    # without flaws (every particle at f_t): one run per level, a step
    out["deterministic"] = [{k: r[k] for k in ("pga", "first_damage_t", "first_damage_site", "dfrac_end",
                                               "detach_t") + MODES} for r in det]
    for a in levels:
        rs = [r for r in runs if r["pga"] == a]
        row = {"pga": a, "n": len(rs), "wall_s_median": float(np.median([r["wall_s"] for r in rs]))}
        for m in MODES:
            k = sum(1 for r in rs if r[m])
            row[m] = {"count": k, "p": k / len(rs), "ci": koyna_odds.wilson(k, len(rs))}
        ft = [r["first_damage_t"] for r in rs if r["first_damage_t"] is not None
              and np.isfinite(r["first_damage_t"])]
        row["damaged_runs"] = len(ft)
        row["first_damage_t_median"] = float(np.median(ft)) if ft else float("nan")
        row["dfrac_end_median"] = float(np.median([r["dfrac_end"] for r in rs]))
        out["levels"].append(row)
    for m in MODES:
        out["fits"][m] = lognormal_fit([r["pga"] for r in out["levels"]],
                                       [r[m]["count"] for r in out["levels"]],
                                       [r["n"] for r in out["levels"]])
    out["runs"] = len(runs)
    out["wall_s_total"] = float(sum(r["wall_s"] for r in runs))
    out["wall_s_median"] = float(np.median([r["wall_s"] for r in runs]))
    return out


def plot(stats, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 5))
    a = np.array([r["pga"] for r in stats["levels"]])
    grid = np.exp(np.linspace(math.log(0.8 * a.min()), math.log(1.2 * a.max()), 400))
    names = {"neck": "crack through the neck", "detached": "crest cut off"}
    # the modes side by side at each level: offsets by a factor, the x axis is logarithmic
    for m, c, off in (("neck", "tab:blue", 0.97), ("detached", "tab:red", 1.03)):
        p = np.array([r[m]["p"] for r in stats["levels"]])
        lo = np.array([r[m]["ci"][0] for r in stats["levels"]])
        hi = np.array([r[m]["ci"][1] for r in stats["levels"]])
        ax.errorbar(a * off, p, yerr=[p - lo, hi - p], fmt="o", color=c, capsize=3,
                    label="{}: 8 seeds per level, 95 % Wilson".format(names[m]).replace(
                        "8", str(stats["levels"][0]["n"]), 1))
        d = stats.get("deterministic", [])
        if d:
            ax.plot([r["pga"] * off * off for r in d], [1.0 if r[m] else 0.0 for r in d], "x", color=c,
                    ms=8, label="{}: without flaws".format(names[m]))
        f = stats["fits"][m]
        if f:
            ax.plot(grid, [phi(math.log(g / f["theta"]) / f["beta"]) for g in grid], color=c,
                    label="lognormal fit: median {:.3f} g, beta {}".format(
                        f["theta"], "{:.2f}".format(f["beta"]) if not f["separated"]
                        else "not resolved (< {:.2f})".format(1.05 * BETA_MIN)))
    ax.set_xscale("log")
    # a tick per level, leaving out those too close to the previous tick to read
    ticks = []
    for x in a:
        if not ticks or math.log(x / ticks[-1]) > 0.2:
            ticks.append(x)
    ax.set_xticks(ticks)
    ax.set_xticklabels(["{:g}".format(x) for x in ticks], fontsize=8)
    ax.minorticks_off()
    ax.set_xlabel("peak ground acceleration of the record [g]")
    ax.set_ylabel("probability of failure")
    ax.set_ylim(-0.03, 1.03)
    ax.set_title("Koyna dam, engineering scene (dx = 1 m, El Centro N-S, 4 s): fragility", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="center right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def parse_levels(text):
    return [float(x) for x in text.split(",") if x]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd")
    r = sub.add_parser("run")
    r.add_argument("--pga", required=True, help="levels in g, e.g. 0.2,0.35,0.5")
    r.add_argument("--seeds", required=True, help="e.g. 1-8")
    koyna_odds.add_run_arguments(r)
    r.add_argument("--keep-dumps", action="store_true")
    koyna_odds.add_report_arguments(sub.add_parser("report"))
    a = ap.parse_args()
    if a.cmd == "run":
        seeds = koyna_odds.parse_seeds(a.seeds)
        jobs = [(g, s) for g in parse_levels(a.pga) for s in seeds]
        os.makedirs(a.outdir, exist_ok=True)
        sys.exit(koyna_odds.run_pool(a.jobs, lambda j: ("pga {:g} seed {}".format(*j), one_run(a, *j)[2]), jobs))
    elif a.cmd == "report":
        stats, _, _ = koyna_odds.report(a, collect, statistics)
        if a.plot:
            plot(stats, a.plot)
    else:
        ap.print_help()
        sys.exit(2)


if __name__ == "__main__":
    main()
