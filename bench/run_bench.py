#!/usr/bin/python3
"""Benchmark harness of DAMAGE-SPH: cost per particle-step of pair_style
dsph/solid on 2D and 3D elastic blocks, the cost of the damage model, the
Koyna scene (and the extrapolated wall time of its full run), 1 vs 2 MPI
ranks, and the MACHDYN anchors smd/ulsph and smd/tlsph run in the same
LAMMPS executable as DAMAGE-SPH (loaded as a plugin).

  PYTHONPATH=python python3 bench/run_bench.py                      # all cases (6 to 7 minutes on 2 idle cores)
  PYTHONPATH=python python3 bench/run_bench.py --quick              # smoke run (under 30 s)
  PYTHONPATH=python python3 bench/run_bench.py --cases anchors,koyna --repeat 5
  PYTHONPATH=python python3 bench/run_bench.py --plot bench/results.csv   # draws bench/scaling.png

Wall time is LAMMPS' "Loop time" (the whole time step, all sections),
the median of --repeat runs; the runs of one case are interleaved (A B C
A B C ...). The binaries are copied to a temporary folder first, so a
rebuild of build/ while the harness runs does not change what is measured.
Standard library only (matplotlib for --plot). See bench/README.md.
"""
import argparse
import csv
import datetime
import hashlib
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

from dsph_analysis.lammps_log import parse_log

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
CACHE = os.environ.get("DSPH_CACHE", "/var/cache/damage-sph")

CHILD = [None]   # pid of the LAMMPS run in progress

ALL_CASES = ["block2d", "block3d", "damage", "koyna", "parallel", "anchors"]

# (nx, ny, nz, steps): a block of nx x ny (x nz) has (nx+1)(ny+1)(nz+1) particles
BLOCK2D = [(100, 60, 0, 2000), (316, 190, 0, 200), (1000, 600, 0, 20)]
BLOCK3D = [(21, 21, 21, 200), (45, 45, 45, 20), (99, 99, 99, 10)]
QUICK_BLOCK2D = [(100, 60, 0, 200), (316, 190, 0, 20)]
QUICK_BLOCK3D = [(21, 21, 21, 20)]
SMALL = {2: (10, 6, 0), 3: (5, 5, 5)}   # tiny runs: the RSS baseline

CSV_COLUMNS = [
    ("case", "case name"),
    ("code", "dsph (pair_style dsph/solid), dsph_noart (artstress off), ulsph (smd/ulsph), tlsph (smd/tlsph)"),
    ("variant", "material, initial state (sine: half-sine velocity; checker: and a density checkerboard, half the "
                "particles in tension from the start, the same at every size), rank count, or Koyna phase"),
    ("binary", "built-in (build/lmp, styles compiled in) or plugin (PLUGIN+MACHDYN LAMMPS, DAMAGE-SPH loaded with plugin load)"),
    ("N", "particles"),
    ("dim", "dimension"),
    ("steps", "time steps of the timed run"),
    ("neighs_half", "LAMMPS 'Ave neighs/atom' (half list: each pair counted once; about half the kernel neighbours)"),
    ("ranks", "MPI ranks"),
    ("wall_s", "median over the repeats of LAMMPS 'Loop time' (whole step, s)"),
    ("wall_s_all", "all repeats, s"),
    ("psteps_per_s", "particle-steps per second of wall time = N steps / wall_s"),
    ("us_per_pstep", "wall microseconds per particle-step = 1e6 wall_s / (N steps) (not multiplied by ranks)"),
    ("pair_s", "'Pair' section of the median run (dsph/solid: force pass), s"),
    ("neigh_s", "'Neigh' section, s"),
    ("modify_s", "'Modify' section (dsph/solid: rate pass in fix dsph/integrate pre_force, and the integration), s"),
    ("comm_s", "'Comm' section, s"),
    ("cpu_pct", "LAMMPS '% CPU use' of the median run (below ~95: the core was shared)"),
    ("cpu_us_per_pstep", "us_per_pstep * cpu_pct / 100: CPU time per particle-step, the estimate to use where the core was shared"),
    ("rss_kB", "peak resident set size of the run (largest process; per rank with 2 ranks), kB (getrusage of the child)"),
    ("rss_small_kB", "peak RSS of a tiny run (same code, dimension, ranks), kB"),
    ("rss_B_per_particle", "(rss_kB - rss_small_kB) * 1024 / N per rank: bytes per particle beyond the fixed footprint"),
    ("sanity", "stability check of the run (atoms kept, largest speed; starts at 0.1 m/s)"),
]


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except OSError:
        return ""


def show(path):
    """A path for the header: relative to the repository, or under $DSPH_CACHE, else its name only."""
    path = os.path.abspath(path)
    if path.startswith(REPO + os.sep):
        return os.path.relpath(path, REPO)
    if path.startswith(os.path.abspath(CACHE) + os.sep):
        return "$DSPH_CACHE/" + os.path.relpath(path, os.path.abspath(CACHE))
    return "%s (outside the repository)" % os.path.basename(path)


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()[:12]


def busy_cores(interval=1.0):
    """Cores busy (any process) over `interval` s, from /proc/stat."""
    def snap():
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
        return sum(v), v[3] + (v[4] if len(v) > 4 else 0)
    try:
        t1, i1 = snap()
        time.sleep(interval)
        t2, i2 = snap()
    except (OSError, ValueError):
        return None
    if t2 == t1:
        return None
    return (1.0 - (i2 - i1) / float(t2 - t1)) * (os.cpu_count() or 1)


class Runner:
    def __init__(self, args, tmp):
        self.args = args
        self.tmp = tmp
        self.count = 0
        self.rows = []
        self.small_rss = {}
        self.retried = 0
        self.waited = 0.0

    def wait_idle(self, ranks):
        """Wait (at most --wait-idle s) until `ranks` cores are idle, from /proc/stat over 1 s."""
        if self.args.wait_idle <= 0 or not os.path.exists("/proc/stat"):
            return
        ncpu = os.cpu_count() or 1
        t0 = time.time()
        while True:
            busy = busy_cores()
            if busy is None or busy <= ncpu - ranks + 0.25:
                break
            if time.time() - t0 > self.args.wait_idle:
                print("   (still %.1f of %d cores busy after %.0f s: running anyway)" % (busy, ncpu, time.time() - t0), flush=True)
                break
            time.sleep(2.0)
        self.waited += time.time() - t0

    def run(self, exe, inp, vars_, ranks=1, cwd=None, tag="run", retry=0):
        """Run LAMMPS once; returns (runs, extra, rss_kB)."""
        if tag != "small":
            self.wait_idle(ranks)
        self.count += 1
        log = os.path.join(self.tmp, "log.%s.%d" % (tag, self.count))
        cmd = []
        if ranks > 1:
            cmd = [self.args.mpirun]
            if hasattr(os, "geteuid") and os.geteuid() == 0:
                cmd.append("--allow-run-as-root")
            cmd += ["--oversubscribe", "-np", str(ranks)]
        cmd += [exe, "-in", inp, "-log", log, "-screen", "none", "-nocite"]
        for k, v in vars_.items():
            cmd += ["-var", k] + str(v).split()
        env = dict(os.environ, OMP_NUM_THREADS="1")
        if self.args.verbose:
            print("   $", " ".join(cmd), flush=True)
        p = subprocess.Popen(cmd, cwd=cwd or self.tmp, env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        CHILD[0] = p.pid
        out = p.stdout.read().decode(errors="replace")
        _, status, ru = os.wait4(p.pid, 0)
        CHILD[0] = None
        p.returncode = os.waitstatus_to_exitcode(status) if hasattr(os, "waitstatus_to_exitcode") else status
        if p.returncode != 0 or not os.path.exists(log):
            tail = out[-2000:]
            if os.path.exists(log):
                with open(log, errors="replace") as f:
                    tail = f.read()[-2000:]
            raise RuntimeError("LAMMPS failed (%s): %s\n%s" % (p.returncode, " ".join(cmd), tail))
        runs, extra = parse_log(log)
        if not self.args.keep_logs:
            os.remove(log)
        cpu = last_run(runs)["cpu"] if runs else None
        if tag != "small" and cpu is not None and cpu < self.args.min_cpu and retry < self.args.retries:
            # the core was taken by another process during the run: its wall time is not the code's
            self.retried += 1
            print("   (%s: %.0f%% CPU use, below --min-cpu %.0f: run again)" % (tag, cpu, self.args.min_cpu), flush=True)
            return self.run(exe, inp, vars_, ranks, cwd, tag, retry + 1)
        return runs, extra, ru.ru_maxrss

    # ---- one measured configuration -------------------------------------
    def record(self, case, code, variant, binary, dim, ranks, results, runs_pick, sanity_key, rss_base=True, exe=None):
        """results: list of (runs, extra, rss) over the repeats."""
        picks = [runs_pick(r[0]) for r in results]
        walls = [p["loop"] for p in picks]
        med = statistics.median(walls)
        imed = min(range(len(walls)), key=lambda i: abs(walls[i] - med))
        p = picks[imed]
        N, steps = p["natoms"], p["steps"]
        rss = max(r[2] for r in results)
        exe = exe or (self.plmp if binary == "plugin" else self.lmp)
        small = self.small_rss.get((code, dim, ranks, exe)) if rss_base else None
        per = (rss - small) * 1024.0 / (N / ranks) if small is not None else None
        sanity = ""
        for line in results[imed][1]:
            if sanity_key and line.startswith(sanity_key):
                sanity = re.sub(r"^(SANITY code \S+|KOYNA end:)\s*", "", line)
        row = dict(case=case, code=code, variant=variant, binary=binary, N=N, dim=dim, steps=steps,
                   neighs_half="%.2f" % p["neighs"] if p["neighs"] is not None else "",
                   ranks=ranks, wall_s="%.4f" % med, wall_s_all=";".join("%.4f" % w for w in walls),
                   psteps_per_s="%.4g" % (N * steps / med),
                   us_per_pstep="%.4f" % (1e6 * med / (N * steps)),
                   pair_s="%.4f" % p["sec"].get("Pair", 0.0), neigh_s="%.4f" % p["sec"].get("Neigh", 0.0),
                   modify_s="%.4f" % p["sec"].get("Modify", 0.0), comm_s="%.4f" % p["sec"].get("Comm", 0.0),
                   cpu_pct="%.1f" % p["cpu"] if p["cpu"] is not None else "",
                   cpu_us_per_pstep="%.4f" % (1e6 * med / (N * steps) * p["cpu"] / 100.0) if p["cpu"] is not None else "",
                   rss_kB=rss, rss_small_kB=small if small is not None else "",
                   rss_B_per_particle="%.0f" % per if per is not None else "",
                   sanity=sanity)
        self.rows.append(row)
        print("  %-9s %-10s %-11s N=%-8d %dD steps=%-5d ranks=%d  %8.4f us/pstep  wall %7.3f s  "
              "neighs %s  cpu %s%% (%s us cpu)  rss %d kB (%s B/particle)  %s"
              % (case, code, variant, N, dim, steps, ranks, float(row["us_per_pstep"]), med,
                 row["neighs_half"], row["cpu_pct"], row["cpu_us_per_pstep"], rss, row["rss_B_per_particle"] or "-",
                 sanity), flush=True)
        return row

    def small(self, code, dim, ranks, exe, inp, vars_):
        key = (code, dim, ranks, exe)
        if key in self.small_rss:
            return
        nx, ny, nz = SMALL[dim]
        v = dict(vars_, nx=nx, ny=ny, nz=nz, steps=10, thermo=10)
        _, _, rss = self.run(exe, inp, v, ranks=ranks, tag="small")
        self.small_rss[key] = rss


def last_run(runs):
    return max(runs, key=lambda r: r["steps"])


def block_vars(nx, ny, nz, steps, **kw):
    v = dict(nx=nx, ny=ny, nz=nz, steps=steps, thermo=max(steps // 2, 1),
             pot=os.path.join(REPO, "potentials", "koyna.dsph"))
    v.update(kw)
    return v


def interleave(R, configs, repeat):
    """configs: list of (label, fn) with fn() -> (runs, extra, rss).
    Runs A B C A B C ...; returns {label: [results]}."""
    out = {c[0]: [] for c in configs}
    for _ in range(repeat):
        for label, fn in configs:
            out[label].append(fn())
    return out


# ---- cases -----------------------------------------------------------------

def case_block(R, dim):
    a = R.args
    sizes = {2: QUICK_BLOCK2D if a.quick else BLOCK2D, 3: QUICK_BLOCK3D if a.quick else BLOCK3D}[dim]
    inp = os.path.join(HERE, "in.block_bench")
    R.small("dsph", dim, 1, R.lmp, inp, block_vars(0, 0, 0, 10, mat="concrete"))
    for nx, ny, nz in [(s[0], s[1], s[2]) for s in sizes]:
        steps = [s[3] for s in sizes if s[:3] == (nx, ny, nz)][0]
        v = block_vars(nx, ny, nz, steps, mat="concrete", init="checker")
        res = interleave(R, [("x", lambda: R.run(R.lmp, inp, v, tag="block"))], a.repeat)["x"]
        R.record("block%dd" % dim, "dsph", "concrete checker", "built-in", dim, 1, res, last_run, "SANITY")


def case_damage(R):
    a = R.args
    inp = os.path.join(HERE, "in.block_bench")
    steps = 200 if a.quick else 2000
    R.small("dsph", 2, 1, R.lmp, inp, block_vars(0, 0, 0, 10, mat="concrete"))
    cfg = [(m, (lambda m=m: R.run(R.lmp, inp, block_vars(100, 60, 0, steps, mat=m, init="checker"), tag="damage")))
           for m in ("basalt", "concrete")]
    res = interleave(R, cfg, a.repeat)
    rows = {m: R.record("damage", "dsph", m + " checker", "built-in", 2, 1, res[m], last_run, "SANITY") for m in res}
    r = float(rows["concrete"]["us_per_pstep"]) / float(rows["basalt"]["us_per_pstep"])
    print("  damage: concrete (Grady-Kipp) / basalt (no damage work) = %.3f per particle-step" % r)
    R.summary.append("damage on/off (concrete/basalt, 6e3 2D): %.3f" % r)


def koyna_defaults(path):
    d = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"variable\s+(\w+)\s+index\s+(\S+)", line)
            if m and m.group(1) not in d:
                d[m.group(1)] = m.group(2)
    return d


def case_koyna(R):
    a = R.args
    inp = os.path.join(REPO, "examples", "koyna", "koyna.in")
    defaults = koyna_defaults(inp)
    full_settle, full_tend = float(defaults["tsettle"]), float(defaults["tend"])
    seg = dict(tsettle=0.01, tend=0.01) if a.quick else dict(tsettle=0.02, tend=0.05)
    wd = os.path.join(R.tmp, "koyna")
    os.makedirs(wd, exist_ok=True)
    v = dict(seg, img_every=0, tag="bench", pot=os.path.join(REPO, "potentials", "koyna.dsph"))
    cfg = [("%d" % n, (lambda n=n: R.run(R.lmp, inp, v, ranks=n, cwd=wd, tag="koyna"))) for n in (1, 2)]
    res = interleave(R, cfg, a.repeat)
    ext = {}
    for n in ("1", "2"):
        settle = [r[0][0] for r in res[n]]          # first run: damped settling
        shake = [r[0][-1] for r in res[n]]          # last run: shaking
        for phase, pick in (("settle", lambda runs: runs[0]), ("shake", lambda runs: runs[-1])):
            R.record("koyna", "dsph", "%s %s rank%s" % (phase, n, "s" if n != "1" else ""), "built-in",
                     2, int(n), res[n], pick, "KOYNA end", rss_base=False)
        dt = shake[0]["dt"]
        ns_full = round(full_settle / dt)   # koyna.in: nout*round(tsettle/out_every) = tsettle/dt
        nk_full = round(full_tend / dt)
        t_settle = statistics.median(p["loop"] / p["steps"] for p in settle)
        t_shake = statistics.median(p["loop"] / p["steps"] for p in shake)
        ext[n] = ns_full * t_settle + nk_full * t_shake
        steps_s = statistics.median(p["steps"] / p["loop"] for p in shake)
        print("  koyna %s rank(s): %.0f steps/s shaking, %.0f steps/s settling; full run (%d + %d steps, dt %.4g s) "
              "extrapolated %.1f s" % (n, steps_s, 1.0 / t_settle, ns_full, nk_full, dt, ext[n]))
        R.summary.append("Koyna full run (%d steps) extrapolated on %s rank(s): %.0f s (%.0f steps/s shaking)"
                         % (ns_full + nk_full, n, ext[n], steps_s))
    print("  koyna: 1 rank / 2 ranks = %.2f (parallel efficiency %.2f)" % (ext["1"] / ext["2"], ext["1"] / (2 * ext["2"])))


def case_parallel(R):
    a = R.args
    if not R.plugin_ok():
        return
    steps = 20 if a.quick else 200
    dsph_in = os.path.join(HERE, "in.block_bench")
    ul_in = os.path.join(HERE, "in.ulsph_block")
    dv = block_vars(316, 190, 0, steps, mat="concrete", plugin="yes", plugin_so=R.so)
    uv = block_vars(316, 190, 0, steps, mat="concrete")
    for n in (1, 2):
        R.small("dsph", 2, n, R.plmp, dsph_in, dv)
        R.small("ulsph", 2, n, R.plmp, ul_in, uv)
    cfg = [("dsph 1", lambda: R.run(R.plmp, dsph_in, dv, ranks=1, tag="par")),
           ("dsph 2", lambda: R.run(R.plmp, dsph_in, dv, ranks=2, tag="par")),
           ("ulsph 1", lambda: R.run(R.plmp, ul_in, uv, ranks=1, tag="par")),
           ("ulsph 2", lambda: R.run(R.plmp, ul_in, uv, ranks=2, tag="par"))]
    res = interleave(R, cfg, a.repeat)
    w = {}
    for label in res:
        code, n = label.split()
        row = R.record("parallel", code, "sine %s rank%s" % (n, "s" if n != "1" else ""), "plugin", 2, int(n),
                       res[label], last_run, "SANITY")
        w[label] = float(row["wall_s"])
    for code in ("dsph", "ulsph"):
        e = w[code + " 1"] / (2 * w[code + " 2"])
        print("  parallel %s: t1 = %.3f s, t2 = %.3f s, efficiency t1/(2 t2) = %.2f" % (code, w[code + " 1"], w[code + " 2"], e))
        R.summary.append("parallel efficiency 1 -> 2 ranks, 6e4 2D, %s: %.2f" % (code, e))


def case_anchors(R):
    a = R.args
    if not R.plugin_ok():
        return
    steps = 100 if a.quick else 1000
    dsph_in = os.path.join(HERE, "in.block_bench")
    dv = block_vars(100, 60, 0, steps, mat="concrete", plugin="yes", plugin_so=R.so)
    dnv = dict(dv, art="off")
    uv = block_vars(100, 60, 0, steps, mat="concrete")
    ins = {"dsph": dsph_in, "dsph_noart": dsph_in, "ulsph": os.path.join(HERE, "in.ulsph_block"),
           "tlsph": os.path.join(HERE, "in.tlsph_block")}
    vs = {"dsph": dv, "dsph_noart": dnv, "ulsph": uv, "tlsph": uv}
    for c in ins:
        R.small(c, 2, 1, R.plmp, ins[c], vs[c])
    cfg = [(c, (lambda c=c: R.run(R.plmp, ins[c], vs[c], tag="anchor"))) for c in ins]
    res = interleave(R, cfg, a.repeat)
    us, cu = {}, {}
    for c in ins:
        row = R.record("anchors", c, "concrete sine", "plugin", 2, 1, res[c], last_run, "SANITY")
        us[c] = float(row["us_per_pstep"])
        cu[c] = float(row["cpu_us_per_pstep"] or row["us_per_pstep"])
    # per-round ratios show the spread of the interleaved pairs
    for c in ("ulsph", "tlsph"):
        rr = [last_run(x[0])["loop"] / last_run(y[0])["loop"] for x, y in zip(res[c], res["dsph"])]
        print("  anchors: t_%s / t_dsph = %.2f per particle-step (rounds: %s; CPU time: %.2f); "
              "vs dsph artstress off: %.2f (CPU time: %.2f)"
              % (c, us[c] / us["dsph"], " ".join("%.2f" % x for x in rr), cu[c] / cu["dsph"],
                 us[c] / us["dsph_noart"], cu[c] / cu["dsph_noart"]))
        R.summary.append("t_%s / t_dsph per particle-step (6e3 2D, same binary): %.2f (%.2f vs artstress off); "
                         "CPU time %.2f (%.2f)" % (c, us[c] / us["dsph"], us[c] / us["dsph_noart"],
                                                   cu[c] / cu["dsph"], cu[c] / cu["dsph_noart"]))


# ---- plot --------------------------------------------------------------------

def read_csv(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))


def table(csv_path):
    """The CSV as a Markdown table (as in bench/README.md)."""
    rows = read_csv(csv_path)
    print("| case | code | variant | N | dim | steps | ranks | neighs (half list) | wall µs/particle-step "
          "| CPU use % | CPU µs/particle-step | peak RSS MB | RSS B/particle |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in rows:
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.0f | %s |"
              % (r["case"], r["code"], r["variant"], r["N"], r["dim"], r["steps"], r["ranks"], r["neighs_half"],
                 "%.3f" % float(r["us_per_pstep"]), "%.0f" % float(r["cpu_pct"]) if r["cpu_pct"] else "",
                 "%.3f" % float(r["cpu_us_per_pstep"]) if r.get("cpu_us_per_pstep") else "",
                 int(r["rss_kB"]) / 1024.0, r["rss_B_per_particle"]))


def plot(csv_path, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = read_csv(csv_path)
    fig, ax = plt.subplots(figsize=(8.0, 6.2), dpi=130)
    styles = {2: ("tab:blue", "o", "2D block (plane strain)"), 3: ("tab:red", "s", "3D block")}
    for dim in (2, 3):
        sel = sorted((r for r in rows if r["case"] == "block%dd" % dim), key=lambda r: int(r["N"]))
        if not sel:
            continue
        N = [int(r["N"]) for r in sel]
        us = [float(r["us_per_pstep"]) for r in sel]
        lo = [max(0.0, u - min(float(w) for w in r["wall_s_all"].split(";")) * 1e6 / (int(r["N"]) * int(r["steps"])))
              for u, r in zip(us, sel)]
        hi = [max(0.0, max(float(w) for w in r["wall_s_all"].split(";")) * 1e6 / (int(r["N"]) * int(r["steps"])) - u)
              for u, r in zip(us, sel)]
        c, m, lab = styles[dim]
        nb = statistics.median(2 * float(r["neighs_half"]) for r in sel)
        ax.errorbar(N, us, yerr=[lo, hi], color=c, marker=m, capsize=3,
                    label="dsph/solid, %s, density checkerboard start,\n%.0f neighbours per particle (median)" % (lab, nb))
        for n, u in zip(N, us):
            ax.annotate("%.2f" % u, (n, u), textcoords="offset points", xytext=(6, 6), fontsize=8, color=c)
    anch = [r for r in rows if r["case"] == "anchors"]
    marks = {"ulsph": ("tab:green", "^", "anchor: smd/ulsph (MACHDYN)"),
             "tlsph": ("tab:purple", "v", "anchor: smd/tlsph (MACHDYN)"),
             "dsph": ("tab:blue", "x", "anchor: dsph/solid (plugin)\n(anchors: one executable, 2D, sine start)")}
    for code, (c, m, lab) in marks.items():
        for r in anch:
            if r["code"] == code:
                ax.plot(int(r["N"]), float(r["us_per_pstep"]), linestyle="none", color=c, marker=m,
                        markersize=8, label=lab)
                if code != "dsph":
                    ax.annotate("%.2f" % float(r["us_per_pstep"]), (int(r["N"]), float(r["us_per_pstep"])),
                                textcoords="offset points", xytext=(-30, -3), fontsize=8, color=c)
    ax.set_xscale("log")
    ax.set_xlim(2e3, 3e6)
    ymax = max([float(r["us_per_pstep"]) for r in rows if r["case"] in ("block2d", "block3d", "anchors")] + [1.0])
    ax.set_ylim(0, 1.15 * ymax)
    ax.set_xlabel("particles N")
    ax.set_ylabel("wall time per particle-step [µs]")
    ax.set_title("Cost per particle and time step, 1 core\n(median of repeats, bars: min-max)", fontsize=11)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, frameon=False)
    fig.tight_layout()
    fig.savefig(png)
    print("wrote", png)


# ---- main --------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", default=",".join(ALL_CASES),
                    help="comma-separated subset of: %s (default: all)" % ",".join(ALL_CASES))
    ap.add_argument("--quick", action="store_true", help="smoke run: small sizes, few steps, 1 repeat")
    ap.add_argument("--repeat", type=int, default=None, help="runs per configuration, median reported (default 3; 1 with --quick)")
    ap.add_argument("--csv", default=os.path.join(HERE, "results.csv"), help="CSV output (default bench/results.csv)")
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lmp"), help="LAMMPS with DAMAGE-SPH built in (default build/lmp)")
    ap.add_argument("--plugin-lmp", default=os.path.join(CACHE, "lammps-plugin", "bin", "lmp"),
                    help="LAMMPS with PLUGIN and MACHDYN (default $DSPH_CACHE/lammps-plugin/bin/lmp, "
                         "DSPH_CACHE=/var/cache/damage-sph as in tools/build-lammps.sh)")
    ap.add_argument("--plugin-so", default=os.path.join(REPO, "build", "dsphplugin.so"), help="DAMAGE-SPH plugin (default build/dsphplugin.so)")
    ap.add_argument("--mpirun", default="mpirun", help="MPI launcher for the 2-rank runs (Open MPI options used)")
    ap.add_argument("--plot", metavar="CSV", help="only draw the scaling plot from CSV")
    ap.add_argument("--table", metavar="CSV", help="only print CSV as a Markdown table")
    ap.add_argument("--png", default=os.path.join(HERE, "scaling.png"), help="plot file (default bench/scaling.png)")
    ap.add_argument("--min-cpu", type=float, default=90.0,
                    help="rerun a run whose LAMMPS '%% CPU use' is below this (the core was shared; default 90)")
    ap.add_argument("--retries", type=int, default=2, help="reruns at most per run for --min-cpu (default 2)")
    ap.add_argument("--wait-idle", type=float, default=0.0,
                    help="before each run wait up to this many s for enough idle cores (/proc/stat; default 0: no wait)")
    ap.add_argument("--note", default="", help="text for the header (e.g. which source the binaries were built from)")
    ap.add_argument("--keep-logs", action="store_true", help="keep the LAMMPS logs (in the temporary folder, printed)")
    ap.add_argument("-v", "--verbose", action="store_true", help="print each command")
    a = ap.parse_args()
    if a.plot:
        plot(a.plot, a.png)
        return 0
    if a.table:
        table(a.table)
        return 0
    if a.repeat is None:
        a.repeat = 1 if a.quick else 3
    cases = [c.strip() for c in a.cases.split(",") if c.strip()]
    bad = [c for c in cases if c not in ALL_CASES]
    if bad:
        ap.error("unknown case(s) %s; choose from %s" % (",".join(bad), ",".join(ALL_CASES)))

    def on_term(*_):   # stop the LAMMPS run and clean up the temporary folder when killed
        if CHILD[0] is not None:
            try:
                os.kill(CHILD[0], signal.SIGTERM)
            except OSError:
                pass
        sys.exit(143)
    signal.signal(signal.SIGTERM, on_term)
    tmp = tempfile.mkdtemp(prefix="dsph-bench-")
    R = Runner(a, tmp)
    R.summary = []
    R.lmp = os.path.join(tmp, "lmp")
    shutil.copy2(a.lmp, R.lmp)
    R.so = None
    R.plmp = None
    if os.path.exists(a.plugin_lmp) and os.path.exists(a.plugin_so):
        R.so = os.path.join(tmp, "dsphplugin.so")
        shutil.copy2(a.plugin_so, R.so)
        R.plmp = a.plugin_lmp

    def plugin_ok():
        if R.plmp is None:
            print("  skipped: no %s or %s (tools/build-lammps.sh builds the PLUGIN+MACHDYN LAMMPS)" % (a.plugin_lmp, a.plugin_so))
            return False
        return True
    R.plugin_ok = plugin_ok

    load = sh("uptime")
    loadavg = os.getloadavg()
    commit = sh("git -C '%s' rev-parse --short HEAD" % REPO)
    dirty = sh("git -C '%s' status --porcelain -- src" % REPO)
    head = [
        "DAMAGE-SPH benchmark, %s" % datetime.datetime.now().strftime("%Y-%m-%d %H:%M"),
        "host: %d cores; uptime: %s" % (os.cpu_count() or 0, load),
        "load average %.2f %.2f %.2f%s" % (loadavg + ("  (> 1: the machine was shared, timings noisy)" if loadavg[0] > 1 else "",)),
        "repository: commit %s%s" % (commit, " with src/ modified" if dirty else ""),
        "built-in: %s (copied, sha256 %s)" % (show(a.lmp), sha(R.lmp)),
        "plugin: %s + %s (copied, sha256 %s)" % (show(a.plugin_lmp), show(a.plugin_so), sha(R.so) if R.so else "-"),
        "cases: %s; repeats %d%s; runs below %.0f%% CPU use rerun up to %d times; wait for idle cores up to %.0f s"
        % (",".join(cases), a.repeat, "; quick" if a.quick else "", a.min_cpu, a.retries, a.wait_idle),
    ]
    if a.note:
        head.append("note: " + a.note)
    for h in head:
        print("# " + h)
    print("# columns: us/pstep = wall (LAMMPS Loop time) microseconds per particle-step; rss: peak RSS; "
          "B/particle = (RSS - RSS of a tiny run) / N", flush=True)
    try:
        return run_cases(a, R, cases, head, tmp)
    finally:
        if not a.keep_logs:
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            print("# logs in", tmp)


def run_cases(a, R, cases, head, tmp):
    t0 = datetime.datetime.now()
    for c in cases:
        print("== %s" % c, flush=True)
        try:
            {"block2d": lambda: case_block(R, 2), "block3d": lambda: case_block(R, 3), "damage": lambda: case_damage(R),
             "koyna": lambda: case_koyna(R), "parallel": lambda: case_parallel(R),
             "anchors": lambda: case_anchors(R)}[c]()
        except RuntimeError as e:
            print("  FAILED: %s" % e, flush=True)
            R.summary.append("%s FAILED" % c)
    el = (datetime.datetime.now() - t0).total_seconds()
    loadavg2 = os.getloadavg()
    with open(a.csv, "w", newline="") as f:
        for h in head:
            f.write("# " + h + "\n")
        f.write("# load average at the end %.2f %.2f %.2f; harness time %.0f s (%.0f s waiting for idle cores); "
                "%d runs, %d rerun for low CPU use\n" % (loadavg2 + (el, R.waited, R.count, R.retried)))
        for k, d in CSV_COLUMNS:
            f.write("# %s: %s\n" % (k, d))
        w = csv.DictWriter(f, fieldnames=[k for k, _ in CSV_COLUMNS])
        w.writeheader()
        for r in R.rows:
            w.writerow(r)
    print("== summary")
    for s in R.summary:
        print("  " + s)
    print("# harness time %.0f s (%.0f s waiting for idle cores); %d runs, %d rerun for low CPU use; "
          "load average at the end %.2f %.2f %.2f; wrote %s" % ((el, R.waited, R.count, R.retried) + loadavg2 + (a.csv,)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
