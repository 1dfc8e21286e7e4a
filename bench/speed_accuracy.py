#!/usr/bin/python3
"""Speed against accuracy: the error of two verification problems against
their analytic answers, and the time the run takes, over resolutions and
the options of pair_style dsph/solid, and for smd/ulsph and smd/tlsph
(MACHDYN) on the same problems, all in one LAMMPS executable (the
PLUGIN+MACHDYN LAMMPS, DAMAGE-SPH loaded with plugin load), one core.

  PYTHONPATH=python python3 bench/speed_accuracy.py                    # all configurations, 3 repeats
  PYTHONPATH=python python3 bench/speed_accuracy.py --problems wave --repeat 5
  PYTHONPATH=python python3 bench/speed_accuracy.py --plot             # table + chart from the CSV only

Problems (inputs bench/in.sa_wave, bench/in.sa_plate):
  wave   P-wave speed in a periodic box (examples/wave): error of the
         measured speed against c_L = sqrt((K + 4G/3)/rho)
  plate  cantilever plate (examples/plate): error of the first-mode period
         against thin-plate theory, T = 0.254129 s (doc/validation/plate.md)

Each run writes its modal velocity; the period is 2 (t_last - t_first) /
(n - 1) over its n zero crossings (linear interpolation), as in the
examples. Time: LAMMPS' Loop time (wall) and Loop time x '% CPU use' (the
CPU time of the loop: an estimate of what the run costs on an idle core
when other processes share the core). Runs are interleaved (all
configurations, then again) and the medians kept. Every run is appended to
bench/speed_accuracy_runs.csv as it ends; the summary (one row per
configuration and resolution) goes to bench/speed_accuracy.csv and the
chart to bench/speed_accuracy.png.
"""
import argparse
import csv
import os
import shutil
import statistics
import subprocess
import tempfile
import time

from dsph_analysis.lammps_log import parse_log
from run_bench import busy_cores   # the harness beside this script

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)

CACHE = os.environ.get("DSPH_CACHE", "/var/cache/damage-sph")
T_PLATE = 0.254129244        # thin-plate period of in.sa_plate [s] (plate.md)
C_WAVE = 5847.05346          # c_L of steel_like [m/s] (elastic.md)

# Configurations: (family, code, settings passed as -var, description).
# dsph: one option changed at a time from the keyword defaults of
# pair_style dsph/solid (hfac 1.25, cubic, visc 1 1, artstress 0.3 4,
# formulation plain, neigh half), which are passed explicitly (the inputs'
# own index values follow the examples, e.g. in.sa_plate: h = dx, artstress off).
KEYWORD_DEFAULTS = {"hfac": "1.25", "kernel": "cubic", "visc": "1.0 1.0", "art": "0.3 4", "form": "plain",
                    "neigh": "half"}
DSPH = [
    ("defaults", {}, "keyword defaults: cubic, h 1.25 dx, artstress 0.3 4, plain, half"),
    ("art off", {"art": "off"}, "artstress off"),
    ("art off, h dx", {"art": "off", "hfac": "1.0"}, "artstress off, h = dx"),
    ("art off, h 1.5", {"art": "off", "hfac": "1.5"}, "artstress off, h = 1.5 dx"),
    ("art off, wendland", {"art": "off", "kernel": "wendland"}, "artstress off, Wendland C2"),
    ("art off, wendland, h 1.5", {"art": "off", "kernel": "wendland", "hfac": "1.5"},
     "artstress off, Wendland C2, h = 1.5 dx"),
    ("art off, corrected", {"art": "off", "form": "corrected"}, "artstress off, formulation corrected"),
    ("art off, corrected, h dx", {"art": "off", "form": "corrected", "hfac": "1.0"},
     "artstress off, formulation corrected, h = dx"),
    ("art off, full list", {"art": "off", "neigh": "full"}, "artstress off, neigh full"),
    ("defaults, h dx", {"hfac": "1.0"}, "artstress 0.3 4, h = dx"),
]
WAVE_ONLY = [
    ("art off, visc off", {"art": "off", "visc": "off"}, "artstress off, visc off (examples/wave)"),
    ("corrected, visc off", {"art": "off", "visc": "off", "form": "corrected"},
     "artstress off, visc off, formulation corrected"),
]
ULSPH = [
    ("ulsph", {"hfac": "1.25"}, "smd/ulsph, support 2.5 dx, Q1 1, no gradient correction"),
    ("ulsph, h dx", {"hfac": "1.0"}, "smd/ulsph, support 2 dx"),
    ("ulsph, corrected", {"hfac": "1.25", "gcorr": "yes"}, "smd/ulsph, support 2.5 dx, *GRADIENT_CORRECTION"),
]
ULSPH_WAVE = [
    ("ulsph, Q1 0", {"hfac": "1.25", "q1": "0.0"}, "smd/ulsph, support 2.5 dx, no artificial viscosity"),
]
TLSPH = [
    ("tlsph", {"hfac": "1.25"}, "smd/tlsph, support 2.5 dx, Q1 = Q2 = 1, hourglass 10"),
    ("tlsph, h dx", {"hfac": "1.0"}, "smd/tlsph, support 2 dx"),
]

RES = {"wave": [20, 40, 80, 160], "plate": [8, 10]}
RESVAR = {"wave": "ppw", "plate": "nh"}
# finer plate resolutions (cost ~ nh^3), run --fine-repeat times: nh 14 for all
# configurations, nh 20 for the defaults and the leaders at nh 14, nh 28 for
# the plate's front (dsph/solid corrected, h = dx) against smd/tlsph
PLATE_FINE = [(14, None), (20, ["defaults", "art off, h dx", "art off, corrected, h dx", "tlsph, h dx"]),
              (28, ["art off, corrected, h dx"])]
FINE_RES = [r for r, _ in PLATE_FINE]

RUN_COLUMNS = ["problem", "family", "code", "res", "repeat", "N", "steps", "dt", "crossings", "measured",
               "expected", "signed_error", "loop_s", "cpu_pct", "cpu_s", "load1", "busy_before", "settings"]
SUM_COLUMNS = ["problem", "family", "code", "res", "N", "steps", "signed_error", "abs_error", "loop_s",
               "loop_s_all", "cpu_s", "cpu_s_all", "cpu_pct", "load1", "pareto", "settings", "description"]


def configs(problems, fine):
    out = []
    for prob in problems:
        fam = [(f, "dsph", dict(KEYWORD_DEFAULTS, **v), d) for f, v, d in DSPH]
        if prob == "wave":
            fam += [(f, "dsph", dict(KEYWORD_DEFAULTS, **v), d) for f, v, d in WAVE_ONLY]
        fam += [(f, "ulsph", v, d) for f, v, d in ULSPH]
        if prob == "wave":
            fam += [(f, "ulsph", v, d) for f, v, d in ULSPH_WAVE]
        if prob == "plate":
            # smd/tlsph cannot run the periodic wave (see doc/performance.md)
            fam += [(f, "tlsph", v, d) for f, v, d in TLSPH]
        for f, code, v, d in fam:
            for r in RES[prob]:
                out.append(dict(problem=prob, family=f, code=code, res=r, vars=v, desc=d))
            for r, only in PLATE_FINE:
                if prob == "plate" and fine and (only is None or f in only):
                    out.append(dict(problem=prob, family=f, code=code, res=r, vars=v, desc=d))
    return out


def settings_str(c):
    return " ".join("%s=%s" % kv for kv in sorted(c["vars"].items())) or "-"


def crossings(path):
    t, q = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                continue
            a = line.split()
            if len(a) >= 3:
                t.append(float(a[1]))
                q.append(float(a[2]))
    tc = []
    for i in range(1, len(q)):
        if q[i - 1] * q[i] < 0.0:
            tc.append(t[i - 1] + (t[i] - t[i - 1]) * q[i - 1] / (q[i - 1] - q[i]))
    return tc


def run_one(a, tmp, c, rep):
    qfile = os.path.join(tmp, "q.dat")
    log = os.path.join(tmp, "log.lammps")
    for p in (qfile, log):
        if os.path.exists(p):
            os.remove(p)
    v = {"code": c["code"], RESVAR[c["problem"]]: str(c["res"]), "plugin": "yes", "plugin_so": a.so,
         "pot": os.path.join(REPO, "potentials", "test_solids.dsph"), "qfile": qfile}
    v.update(c["vars"])
    cmd = [a.lmp, "-in", os.path.join(HERE, "in.sa_" + c["problem"]), "-log", log, "-screen", "none", "-nocite"]
    for k, val in v.items():
        cmd += ["-var", k, val]          # one word each: "0.3 4" stays one value
    busy = busy_cores(0.5)
    with open("/proc/loadavg") as f:
        load1 = float(f.read().split()[0])
    p = subprocess.run(cmd, cwd=tmp, env=dict(os.environ, OMP_NUM_THREADS="1"),
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=a.timeout)
    runs, _ = parse_log(log) if os.path.exists(log) else ([], [])
    if p.returncode != 0 or not runs:
        print("   FAILED (%s): %s" % (p.returncode, " ".join(cmd)), flush=True)
        return None
    r = max(runs, key=lambda x: x["steps"])
    dt = None
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("SA "):
                dt = float(line.split("dt=")[1].split()[0])
    tc = crossings(qfile)
    if len(tc) >= 2:
        T = 2.0 * (tc[-1] - tc[0]) / (len(tc) - 1)
        if c["problem"] == "plate":
            meas, exp = T, T_PLATE
        else:
            meas, exp = c["res"] * 0.01 / T, C_WAVE    # lambda = ppw dx, dx = 0.01
        err = (meas - exp) / exp
    else:
        meas, exp, err = float("nan"), T_PLATE if c["problem"] == "plate" else C_WAVE, float("nan")
    cpu = r["cpu"] if r["cpu"] is not None else 100.0
    return dict(problem=c["problem"], family=c["family"], code=c["code"], res=c["res"], repeat=rep,
                N=r["natoms"], steps=r["steps"], dt="%.6g" % dt if dt else "", crossings=len(tc),
                measured="%.7g" % meas, expected="%.7g" % exp, signed_error="%.5e" % err,
                loop_s="%.4f" % r["loop"], cpu_pct="%.1f" % cpu, cpu_s="%.4f" % (r["loop"] * cpu / 100.0),
                load1="%.2f" % load1, busy_before="%.2f" % busy if busy is not None else "",
                settings=settings_str(c))


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def summarise(runs_csv, out_csv):
    rows = read_rows(runs_csv)
    desc = {}
    for prob in RES:
        for c in configs([prob], True):
            desc[(c["problem"], c["family"])] = c["desc"]
    groups = {}
    for r in rows:
        groups.setdefault((r["problem"], r["family"], r["code"], int(r["res"])), []).append(r)
    out = []
    for (prob, fam, code, res), rs in sorted(groups.items()):
        loops = [float(r["loop_s"]) for r in rs]
        cpus = [float(r["cpu_s"]) for r in rs]
        err = float(rs[0]["signed_error"])
        out.append(dict(problem=prob, family=fam, code=code, res=res, N=rs[0]["N"], steps=rs[0]["steps"],
                        signed_error="%.4e" % err, abs_error="%.4e" % abs(err),
                        loop_s="%.3f" % statistics.median(loops), loop_s_all=";".join("%.3f" % x for x in loops),
                        cpu_s="%.3f" % statistics.median(cpus), cpu_s_all=";".join("%.3f" % x for x in cpus),
                        cpu_pct="%.0f" % statistics.median([float(r["cpu_pct"]) for r in rs]),
                        load1="%.1f" % statistics.median([float(r["load1"]) for r in rs]),
                        pareto="", settings=rs[0]["settings"], description=desc.get((prob, fam), "")))
    # Pareto front per problem, on (CPU time, |error|): no other point is both cheaper and more accurate
    for prob in RES:
        pts = [o for o in out if o["problem"] == prob and o["abs_error"] != "nan"]
        for o in pts:
            t, e = float(o["cpu_s"]), float(o["abs_error"])
            dominated = any(float(p["cpu_s"]) <= t and float(p["abs_error"]) <= e and
                            (float(p["cpu_s"]) < t or float(p["abs_error"]) < e) for p in pts)
            o["pareto"] = "no" if dominated else "yes"
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SUM_COLUMNS)
        w.writeheader()
        w.writerows(out)
    return out


def family_order(rows):
    """(code, family) of the rows in the order of the configuration lists."""
    order = []
    for c in configs(list(RES), True):
        if (c["code"], c["family"]) not in order:
            order.append((c["code"], c["family"]))
    have = {(r["code"], r["family"]) for r in rows}
    return [cf for cf in order if cf in have] + sorted(have - set(order))


def table(rows):
    """Markdown: one row per configuration, one column per resolution, cells
    'signed error, loop CPU s' (bold: on the Pareto front)."""
    for prob in RES:
        rs = [r for r in rows if r["problem"] == prob]
        if not rs:
            continue
        res = sorted({int(r["res"]) for r in rs})
        fams = family_order(rs)
        print("\n%s (%s = %s; cell: signed error, loop CPU time in s; bold: Pareto front)" % (
            prob, RESVAR[prob], "particles per wavelength" if prob == "wave" else "particles across H"))
        print("| code | configuration | " + " | ".join("%s %d" % (RESVAR[prob], x) for x in res) + " |")
        print("| --- | --- | " + " | ".join("---" for _ in res) + " |")
        for code, fam in fams:
            cells = []
            for x in res:
                m = [r for r in rs if r["code"] == code and r["family"] == fam and int(r["res"]) == x]
                if not m:
                    cells.append("")
                    continue
                e = float(m[0]["signed_error"])
                c = "n/a" if e != e else "%+.2f %%, %s" % (100 * e, m[0]["cpu_s"])
                cells.append("**%s**" % c if m[0]["pareto"] == "yes" else c)
            print("| %s | %s | %s |" % (code, fam, " | ".join(cells)))
        cp = [float(r["cpu_pct"]) for r in rs]
        ld = [float(r["load1"]) for r in rs]
        print("\n(%s: %d configurations x resolutions; %%CPU of the runs %.0f-%.0f (median %.0f), "
              "1-min load average %.1f-%.1f)" % (prob, len(rs), min(cp), max(cp), statistics.median(cp), min(ld), max(ld)))


# 20 distinct colours (tab20, dark and light alternating); a family keeps its colour in both panels
COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#b8006e", "#bcbd22",
           "#17becf", "#000080", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5", "#c49c94", "#f7b6d2", "#dbdb8d",
           "#9edae5", "#aec7e8"]
MARKERS = {"dsph": "o", "ulsph": "s", "tlsph": "^"}


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    probs = [p for p in ("plate", "wave") if any(r["problem"] == p for r in rows)]
    fig, axes = plt.subplots(1, len(probs), figsize=(6.5 * len(probs) + 3.2, 6.0), squeeze=False)
    fams = family_order(rows)
    for ax, prob in zip(axes[0], probs):
        rs = [r for r in rows if r["problem"] == prob and r["abs_error"] != "nan"]
        for i, (code, fam) in enumerate(fams):
            pts = sorted([r for r in rs if r["family"] == fam and r["code"] == code], key=lambda r: int(r["res"]))
            if not pts:
                continue
            col = COLOURS[i % len(COLOURS)]
            ax.plot([float(r["cpu_s"]) for r in pts], [100 * float(r["abs_error"]) for r in pts],
                    marker=MARKERS[code], color=col, lw=1, ms=6, mfc="none" if code != "dsph" else col,
                    label="%s: %s" % (code, fam) if code == "dsph" else fam)   # MACHDYN families start with the code
            for r in pts:
                ax.annotate(r["res"], (float(r["cpu_s"]), 100 * float(r["abs_error"])), fontsize=6,
                            xytext=(3, 3), textcoords="offset points", color=col)
        front = sorted([r for r in rs if r["pareto"] == "yes"], key=lambda r: float(r["cpu_s"]))
        if front:
            xs, ys = [], []
            for r in front:
                x, y = float(r["cpu_s"]), 100 * float(r["abs_error"])
                if ys:
                    xs.append(x)
                    ys.append(ys[-1])
                xs.append(x)
                ys.append(y)
            ax.plot(xs, ys, color="black", lw=2.5, alpha=0.35, zorder=0, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator
        ax.yaxis.set_major_locator(FixedLocator([0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50]))
        ax.yaxis.set_minor_locator(NullLocator())
        ax.yaxis.set_major_formatter(FuncFormatter(lambda y, _: "%g" % y))
        ax.set_xlabel("loop CPU time on one core [s] (LAMMPS Loop time x %CPU, median)")
        if prob == "plate":
            ax.set_ylabel("|period error| vs thin-plate theory [%]")
            ax.set_title("cantilever plate, half a period (labels: particles across H)")
        else:
            ax.set_ylabel("|P-wave speed error| vs sqrt((K+4G/3)/rho) [%]")
            ax.set_title("P-wave, 4 periods (labels: particles per wavelength)")
        ax.grid(True, which="both", alpha=0.3)
    # one legend for both panels (a family has the same colour in both)
    handles = {}
    for ax in axes[0]:
        for h, l in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(l, h)
    labels = [("%s: %s" % (c, f) if c == "dsph" else f) for c, f in fams] + ["Pareto front"]
    labels = [l for l in labels if l in handles]
    fig.legend([handles[l] for l in labels], labels, loc="center right", fontsize=7.5,
               title="code: configuration", title_fontsize=8)
    fig.tight_layout(rect=(0, 0, 1.0 - 3.0 / (6.5 * len(probs) + 3.2), 1))
    fig.savefig(png, dpi=110)
    print("wrote", png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--problems", default="plate,wave")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-fine", action="store_true", help="skip the plate at nh = %s" % FINE_RES)
    ap.add_argument("--fine-repeat", type=int, default=1, help="repeats of the plate runs at nh = %s" % FINE_RES)
    ap.add_argument("--only", default="", help="families to run, separated by semicolons (names contain commas; default all)")
    ap.add_argument("--res", default="", help="resolutions to run, comma-separated (default all)")
    ap.add_argument("--lmp", default=os.path.join(CACHE, "lammps-plugin", "bin", "lmp"))
    ap.add_argument("--plugin-so", default=os.path.join(REPO, "build", "dsphplugin.so"))
    ap.add_argument("--runs-csv", default=os.path.join(HERE, "speed_accuracy_runs.csv"))
    ap.add_argument("--csv", default=os.path.join(HERE, "speed_accuracy.csv"))
    ap.add_argument("--png", default=os.path.join(HERE, "speed_accuracy.png"))
    ap.add_argument("--timeout", type=float, default=900.0)
    ap.add_argument("--plot", action="store_true", help="only summarise --runs-csv, print the table, draw the chart")
    a = ap.parse_args()
    if not a.plot:
        tmp = tempfile.mkdtemp(prefix="dsph_sa_")
        # copies: a rebuild while this runs does not change what is measured
        a.so = os.path.join(tmp, "dsphplugin.so")
        shutil.copy2(a.plugin_so, a.so)
        exe = os.path.join(tmp, "lmp")
        shutil.copy2(a.lmp, exe)
        a.lmp = exe
        cs = configs(a.problems.split(","), not a.no_fine)
        if a.only:
            keep = [x.strip() for x in a.only.split(";")]
            cs = [c for c in cs if c["family"] in keep]
        if a.res:
            cs = [c for c in cs if str(c["res"]) in a.res.split(",")]
        new = not os.path.exists(a.runs_csv)
        with open(a.runs_csv, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=RUN_COLUMNS)
            if new:
                w.writeheader()
            t0 = time.time()
            for rep in range(max(a.repeat, a.fine_repeat)):
                for c in cs:
                    fine = c["problem"] == "plate" and c["res"] in FINE_RES
                    if rep >= (a.fine_repeat if fine else a.repeat):
                        continue
                    row = run_one(a, tmp, c, rep)
                    if row:
                        w.writerow(row)
                        f.flush()
                        print("  [%5.0f s] %-5s %-26s %-5s %4d  err %+.3f %%  loop %.2f s  cpu %s %%  load %s"
                              % (time.time() - t0, c["problem"], c["family"], c["code"], c["res"],
                                 100 * float(row["signed_error"]), float(row["loop_s"]), row["cpu_pct"],
                                 row["load1"]), flush=True)
        shutil.rmtree(tmp, ignore_errors=True)
    rows = summarise(a.runs_csv, a.csv)
    table(rows)
    plot(rows, a.png)


if __name__ == "__main__":
    main()
