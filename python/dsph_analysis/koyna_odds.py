"""Failure odds of the Koyna dam over flaw seeds.

With explicit Weibull flaws (koyna.in -var flaws SEED) every seed is one
realisation of the same concrete. This script runs examples/koyna/koyna.in
over many seeds, spread over the cores and restartable, and reports the
distributions of the first-damage time, the damage fraction at 0.44 s and
at the end, and the probability that the crest block detaches, with 95 %
confidence intervals and how they narrow with the number of seeds; the
deterministic run (flaws off: every particle at the threshold strain
eps_min of its volume) is placed in the distribution.

Detachment is a number, not a look: the crest block has detached when no
chain of intact dam particles (D < 0.99) joins the crest (the top 3 rows of
the dam) to the dam foot (the bottom 3 rows), neighbours being the four
nearest lattice sites (distance < 1.2 dx in the positions of the first
frame). A crack one particle wide cuts such a chain; a diagonal one too.

Usage (from the repository root; every run is one LAMMPS process):
  PYTHONPATH=python python3 -m dsph_analysis.koyna_odds run --seeds 1-20 --jobs 2 --outdir odds
  PYTHONPATH=python python3 -m dsph_analysis.koyna_odds run --seeds off --outdir odds      # deterministic
  PYTHONPATH=python python3 -m dsph_analysis.koyna_odds report --outdir odds --json odds.json --plot odds.png
Runs whose result.json exists are not repeated (restart after a stop by
giving the same command). --var NAME VALUE is passed to koyna.in (e.g.
--var tend 1.0); --np N runs each seed on N MPI ranks.
"""

import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys

import numpy as np

from . import koyna_metrics, SOURCE_DIR as ROOT

D_INTACT = 0.99
NEIGH_DX = 1.2
EDGE_ROWS = 3
METRICS = ("first_damage_t", "dfrac_044", "dfrac_end", "detach_t")

# two-sided 95 % Student t quantiles, df = 1 .. 30
T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
        2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
        2.060, 2.056, 2.052, 2.048, 2.045, 2.042)


def t975(df):
    return T975[df - 1] if df <= len(T975) else 1.96


def mean_ci(values):
    """mean, sample standard deviation and the 95 % confidence interval of the mean"""
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    n = len(v)
    if n == 0:
        return {"n": 0}
    m = float(np.mean(v))
    if n == 1:
        return {"n": 1, "mean": m, "std": float("nan"), "ci": [float("nan"), float("nan")],
                "min": m, "max": m, "median": m}
    s = float(np.std(v, ddof=1))
    half = t975(n - 1) * s / math.sqrt(n)
    return {"n": n, "mean": m, "std": s, "ci": [m - half, m + half], "min": float(np.min(v)),
            "max": float(np.max(v)), "median": float(np.median(v))}


def wilson(k, n, z=1.96):
    """95 % Wilson score interval of a proportion k/n"""
    if n == 0:
        return [float("nan"), float("nan")]
    p = k / n
    c = (p + z * z / (2 * n)) / (1 + z * z / n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return [max(0.0, c - h), min(1.0, c + h)]


def detached(x, y, damage, dx):
    """True if no chain of intact particles (D < D_INTACT, 4-neighbour
    lattice links) joins the top EDGE_ROWS rows to the bottom ones."""
    return cut_off(x, y, damage, dx, D_INTACT)


def cut_off(x, y, damage, dx, d_intact, below=None):
    """True if no chain of particles with D < d_intact (4-neighbour lattice
    links) joins the top EDGE_ROWS rows to the bottom EDGE_ROWS rows, or, with
    below, to the particles with y < below: a cut above that height."""
    x, y, damage = (np.asarray(a, dtype=float) for a in (x, y, damage))
    intact = damage < d_intact
    top = y >= y.max() - (EDGE_ROWS - 0.5) * dx
    bottom = y <= y.min() + (EDGE_ROWS - 0.5) * dx if below is None else y < below
    # bin the particles on a grid of cell dx: neighbours are in adjacent cells
    keys = {}
    for k, (xi, yi) in enumerate(zip(x, y)):
        keys.setdefault((int(math.floor(xi / dx)), int(math.floor(yi / dx))), []).append(k)
    seen = np.zeros(len(x), dtype=bool)
    stack = [k for k in np.nonzero(intact & bottom)[0]]
    seen[stack] = True
    r2 = (NEIGH_DX * dx) ** 2
    while stack:
        k = stack.pop()
        if top[k]:
            return False
        cx, cy = int(math.floor(x[k] / dx)), int(math.floor(y[k] / dx))
        for ix in (cx - 1, cx, cx + 1):
            for iy in (cy - 1, cy, cy + 1):
                for j in keys.get((ix, iy), ()):
                    if not seen[j] and intact[j] and (x[j] - x[k]) ** 2 + (y[j] - y[k]) ** 2 < r2:
                        seen[j] = True
                        stack.append(j)
    return True


def run_dir(outdir, seed):
    return os.path.join(outdir, "deterministic" if seed == "off" else "seed_{}".format(seed))


def measure_run(d, dx, tag="k"):
    """The metrics of one finished run in folder d (output prefix tag)."""
    # a path prefix, not a chdir: several runs are measured at once in threads
    m = koyna_metrics.measure(os.path.join(d, tag))
    frames = list(koyna_metrics.read_dump(koyna_metrics.dump_path(os.path.join(d, tag))))
    first, last = frames[0][1], frames[-1][1]
    dam = first["type"] == 1
    if not np.array_equal(first["id"], last["id"]):
        raise RuntimeError("{}: first and last frame have other atoms".format(d))
    m["detached"] = bool(detached(first["x"][dam], first["y"][dam], last["d_dsph_damage"][dam], dx))
    # when: the first frame that is detached (frames and series rows share
    # the cadence, and damage never heals, so a bisection would do; all are cheap)
    t = koyna_metrics.read_series(os.path.join(d, tag + "_series.dat"))["t"]
    m["detach_t"] = float("nan")
    if m["detached"]:
        for k, (_, fr) in enumerate(frames):
            if detached(first["x"][dam], first["y"][dam], fr["d_dsph_damage"][dam], dx):
                m["detach_t"] = float(t[k])
                break
    return {k: m[k] for k in METRICS + ("detached", "t_end", "first_damage_site")}


def one_run(args, seed):
    d = run_dir(args.outdir, seed)
    res = os.path.join(d, "result.json")
    if os.path.exists(res) and not args.remeasure:
        return seed, "kept"
    if os.path.exists(res):
        with open(res) as f:
            v = json.load(f).get("vars", {})
        m = measure_run(d, float(v.get("dx", 1.0)))
        m.update({"seed": seed, "vars": v})
        with open(res + ".new", "w") as f:
            json.dump(m, f, indent=1)
        os.replace(res + ".new", res)
        return seed, "measured again"
    os.makedirs(d, exist_ok=True)
    inp = os.path.abspath(args.input)
    v = {"flaws": seed, "tag": "k", "img_every": 0,
         "pot": os.path.join(ROOT, "potentials", "koyna.dsph"),
         "record": os.path.join(ROOT, "data", "accelerograms", "elcentro_1940_ns.at2")}
    v.update(dict(args.var or []))
    cmd = [os.path.abspath(args.lmp), "-in", inp, "-log", "log.k", "-screen", "none"]
    for k, val in v.items():
        cmd += ["-var", k, str(val)]
    if args.np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.np)] + cmd
    p = subprocess.run(cmd, cwd=d, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    if p.returncode != 0:
        return seed, "failed ({}): {}".format(p.returncode, p.stdout[-400:])
    m = measure_run(d, float(v.get("dx", 1.0)))
    m["seed"] = seed
    m["vars"] = {k: val for k, val in v.items() if k not in ("pot", "record")}
    with open(res + ".new", "w") as f:
        json.dump(m, f, indent=1)
    os.replace(res + ".new", res)
    return seed, "done"


def parse_seeds(text):
    if text == "off":
        return ["off"]
    out = []
    for part in text.split(","):
        if part == "off":
            out.append("off")
        elif "-" in part:
            a, b = part.split("-")
            out += list(range(int(a), int(b) + 1))
        else:
            out.append(int(part))
    return out


def collect(outdir):
    runs, det = [], None
    for name in sorted(os.listdir(outdir)):
        res = os.path.join(outdir, name, "result.json")
        if not os.path.exists(res):
            continue
        with open(res) as f:
            r = json.load(f)
        if name == "deterministic":
            det = r
        else:
            runs.append(r)
    runs.sort(key=lambda r: r["seed"])
    return runs, det


def statistics(runs, det=None):
    out = {"seeds": [r["seed"] for r in runs]}
    for k in METRICS:
        out[k] = mean_ci([r.get(k, float("nan")) for r in runs])
    kdet = sum(1 for r in runs if r["detached"])
    out["detached"] = {"n": len(runs), "count": kdet, "p": kdet / len(runs) if runs else float("nan"),
                       "ci": wilson(kdet, len(runs))}
    # how the interval narrows: the first n seeds
    out["narrowing"] = []
    for n in sorted(set([2, 3, 5, 10, 20, 40, 80, len(runs)])):
        if 2 <= n <= len(runs):
            row = {"n": n}
            for k in METRICS:
                s = mean_ci([r.get(k, float("nan")) for r in runs[:n]])
                row[k] = (s["ci"][1] - s["ci"][0]) / 2 if s["n"] > 1 else float("nan")
            kd = sum(1 for r in runs[:n] if r["detached"])
            w = wilson(kd, n)
            row["detached"] = (w[1] - w[0]) / 2
            out["narrowing"].append(row)
    if det is not None:
        out["deterministic"] = {k: det.get(k, float("nan")) for k in METRICS + ("detached",)}
        # share of the seeds (with a value) below the deterministic value
        out["deterministic_percentile"] = {}
        for k in METRICS:
            v = [r.get(k, float("nan")) for r in runs]
            v = [x for x in v if np.isfinite(x)]
            dk = det.get(k, float("nan"))
            out["deterministic_percentile"][k] = (float(np.mean([x < dk for x in v]))
                                                  if v and np.isfinite(dk) else float("nan"))
    return out


def plot(stats, runs, det, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = {"first_damage_t": "first damage time [s]", "dfrac_044": "damage fraction at 0.44 s",
              "dfrac_end": "damage fraction at the end", "detach_t": "crest detachment time [s]"}
    fig, axs = plt.subplots(2, 3, figsize=(14, 7.5))
    for ax, k in zip(axs.flat, METRICS):
        v = [r.get(k, float("nan")) for r in runs]
        v = [x for x in v if np.isfinite(x)]
        ax.hist(v, bins=max(5, min(20, len(v) // 2)), color="0.6", edgecolor="k")
        s = stats[k]
        if s["n"] > 1:
            ax.axvspan(s["ci"][0], s["ci"][1], color="tab:blue", alpha=0.25,
                       label="95 % CI of the mean")
            ax.axvline(s["mean"], color="tab:blue", label="mean {:.3g}".format(s["mean"]))
        dk = det.get(k, float("nan")) if det is not None else float("nan")
        if np.isfinite(dk):
            ax.axvline(dk, color="tab:red", ls="--", label="deterministic eps_min: {:.3g}".format(dk))
        ax.set_xlabel(labels[k])
        ax.set_ylabel("seeds")
        ax.legend(fontsize=8)
    axs.flat[5].axis("off")
    ax = axs.flat[4]
    rows = stats["narrowing"]
    n = [r["n"] for r in rows]
    for k, c in zip(METRICS, ("tab:blue", "tab:orange", "tab:green", "tab:purple")):
        if stats[k]["n"] < 2:
            continue
        m = abs(stats[k]["mean"]) or 1.0
        pts = [(x, r[k] / m) for x, r in zip(n, rows) if np.isfinite(r[k]) and r[k] > 0]
        if pts:
            ax.plot(*zip(*pts), "o-", color=c, label=labels[k] + " (relative)")
    ax.plot(n, [r["detached"] for r in rows], "s-", color="tab:red",
            label="P(crest detaches), Wilson (absolute)")
    if n:
        ref = rows[-1]["first_damage_t"] / (abs(stats["first_damage_t"]["mean"]) or 1.0)
        ax.plot(n, [ref * math.sqrt(n[-1] / x) for x in n], "k:", label="1/sqrt(N)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(n)
    ax.set_xticklabels([str(x) for x in n])
    ax.minorticks_off()
    ax.set_xlabel("number of seeds N (the first N)")
    ax.set_ylabel("95 % CI half-width")
    ax.legend(fontsize=7)
    d = stats["detached"]
    t_end = runs[0]["t_end"] if runs else float("nan")
    fig.suptitle("Koyna dam over {} flaw seeds, {:.2f} s of shaking: crest detached in {} "
                 "(P = {:.2f}, 95 % CI {:.2f}-{:.2f})".format(d["n"], t_end, d["count"], d["p"],
                                                              d["ci"][0], d["ci"][1]), fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def run_pool(jobs, run_one, items):
    """run_one(item) -> (label, status) for every item, `jobs` at a time,
    each status printed as it comes; 1 if any failed, else 0 (the exit code)"""
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as ex:
        for label, status in ex.map(run_one, items):
            print("{}: {}".format(label, status), flush=True)
            failed += status.startswith("failed")
    return 1 if failed else 0


def add_run_arguments(r):
    """the options of a batch of koyna.in runs (this tool's and koyna_fragility's)"""
    r.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    r.add_argument("--np", type=int, default=1)
    r.add_argument("--outdir", required=True)
    r.add_argument("--lmp", default=os.path.join(ROOT, "build", "lmp"))
    r.add_argument("--input", default=os.path.join(ROOT, "examples", "koyna", "koyna.in"))
    r.add_argument("--var", nargs=2, action="append", metavar=("NAME", "VALUE"))


def report(a, collect, statistics):
    """the report command of this tool and koyna_fragility: the statistics
    of the finished runs in a.outdir printed as JSON (and written to
    a.json); returns (stats, runs, det) for the plot"""
    runs, det = collect(a.outdir)
    if not runs:
        sys.exit("no finished runs in {}".format(a.outdir))
    stats = statistics(runs, det)
    text = json.dumps(stats, indent=1)
    print(text)
    if a.json:
        with open(a.json, "w") as f:
            f.write(text + "\n")
    return stats, runs, det


def add_report_arguments(p):
    p.add_argument("--outdir", required=True)
    p.add_argument("--json")
    p.add_argument("--plot")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd")
    r = sub.add_parser("run")
    r.add_argument("--seeds", required=True, help="e.g. 1-20, 1,5,9, or off (deterministic)")
    add_run_arguments(r)
    r.add_argument("--remeasure", action="store_true",
                   help="measure the finished runs again from their files (no LAMMPS run)")
    add_report_arguments(sub.add_parser("report"))
    a = ap.parse_args()
    if a.cmd == "run":
        os.makedirs(a.outdir, exist_ok=True)
        sys.exit(run_pool(a.jobs, lambda s: ("seed {}".format(s),) + one_run(a, s)[1:],
                          parse_seeds(a.seeds)))
    elif a.cmd == "report":
        stats, runs, det = report(a, collect, statistics)
        if a.plot:
            plot(stats, runs, det, a.plot)
    else:
        ap.print_help()
        sys.exit(2)


if __name__ == "__main__":
    main()
