"""Measure the Koyna findings of one run of examples/koyna/koyna.in.

Usage (from examples/koyna, after a run):
  PYTHONPATH=../../python python3 -m dsph_analysis.koyna_metrics [TAG] [--json]

Reads TAG_series.dat, TAG.bin (or TAG.dump) and TAG_spectrum.dat (TAG defaults to koyna)
and prints, next to the paper's values (SPEC: Das & Cleary):
first damage time and site, damage fraction at 0.37 s, 0.44 s and at the
end, the cycle-mean kinetic energy maximum and its time, the elastic-energy
range, the early wave stress and the spectral peaks.
"""

import argparse
import json
import math
import os
import struct

import numpy as np

PAPER = {
    "first_damage_t": 0.09,
    "first_damage_site": (19.25, 66.5),    # the neck
    "dfrac_037": 0.08,
    "dfrac_044": 0.12,
    "ke_mean_max": 226e6,
    "ke_mean_max_t": 0.35,
    "eel_range": (253e6, 313e6),
    "early_vm": 70e6,
    "ke_peaks": (0.5, 10.0, 19.8, 30.1, 40.2),
    "eel_peaks": (10.0, 20.0),
}

COLS = ("t Dfrac_dam KE_dam KE_base KE_solid Eel_dam Eel_base Eel_solid PE_all W_ground "
        "Evisc Efrac residual vM_max_dam vM_max_base atoms opened").split()


# where damage starts: near the neck (the paper's first crack), in the upper
# dam above it, near the dam-base interface (the paper's late crack), or
# elsewhere in the lower dam
REGIONS = ("neck", "upper", "interface", "lower")
NECK = (19.25, 66.5)


def region_of(x, y):
    r = np.full(len(x), "lower", dtype=object)
    r[y > NECK[1]] = "upper"
    r[y < 8.0] = "interface"
    r[np.hypot(x - NECK[0], y - NECK[1]) < 12.0] = "neck"
    return r


def read_series(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {name: data[:, k] for k, name in enumerate(COLS[: data.shape[1]])}


def dump_path(tag):
    """TAG.bin (koyna.in's default binary dump) or TAG.dump (text,
    -var dump_format text), whichever was written last."""
    have = [p for p in (tag + ".bin", tag + ".dump") if os.path.exists(p)]
    if not have:
        return tag + ".bin"
    return max(have, key=os.path.getmtime)


def read_dump(path, want=None):
    """Yield (step, columns dict) per frame of a dump custom file: text, or
    LAMMPS' binary format when the name ends in .bin."""
    if path.endswith(".bin"):
        yield from read_dump_binary(path, want)
        return
    with open(path) as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: TIMESTEP"):
                continue
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(5):    # box bounds (4 lines), then ITEM: ATOMS
                header = f.readline()
            names = header.split()[2:]
            rows = [f.readline() for _ in range(n)]
            if want is not None and not want(step):
                continue
            arr = np.array([r.split() for r in rows], dtype=float).reshape(n, len(names))
            yield step, {nm: arr[:, k] for k, nm in enumerate(names)}


def read_dump_binary(path, want=None):
    """The frames of a binary dump custom file (the layout LAMMPS writes
    since 2020, with the magic string, revision, units, time and column
    names in each frame's header; read as LAMMPS' tools/binary2txt does)."""
    with open(path, "rb") as f:
        data = f.read()
    pos = 0

    def take(fmt):
        nonlocal pos
        vals = struct.unpack_from("<" + fmt, data, pos)
        pos += struct.calcsize("<" + fmt)
        return vals

    while pos < len(data):
        (marker,) = take("q")
        if marker >= 0:
            raise ValueError("{}: a binary dump without the format header (LAMMPS before 2020)".format(path))
        pos += -marker                        # magic string
        take("ii")                            # endianness, format revision
        step, natoms, triclinic = take("qqi")
        take("6i")                            # boundary flags
        take("9d" if triclinic else "6d")     # box
        (nfield,) = take("i")
        (nunit,) = take("i")
        pos += nunit                          # unit style, in the first frame only
        (has_time,) = take("b")
        if has_time:
            take("d")
        (ncol,) = take("i")
        names = data[pos:pos + ncol].decode().split()
        pos += ncol
        (nchunk,) = take("i")
        chunks = []
        for _ in range(nchunk):
            (n,) = take("i")
            chunks.append(np.frombuffer(data, dtype="<f8", count=n, offset=pos))
            pos += 8 * n
        if want is not None and not want(step):
            continue
        arr = np.concatenate(chunks).reshape(int(natoms), nfield)
        yield step, {nm: arr[:, k] for k, nm in enumerate(names)}


def read_peaks(path):
    """Peak frequencies per value from the fix dsph/spectrum file's PSD columns."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    freq = data[:, 0]
    peaks = []
    for c in range(1, data.shape[1]):
        p = data[:, c]
        idx = [i for i in range(1, len(p) - 1) if p[i] > p[i - 1] and p[i] >= p[i + 1]]
        idx.sort(key=lambda i: -p[i])
        peaks.append(sorted(freq[i] for i in idx[:6]))
    return peaks


def cycle_mean(t, y, period):
    dt = t[1] - t[0]
    n = min(max(1, int(round(period / dt))), len(y))
    m = np.convolve(y, np.ones(n) / n, mode="valid")
    tm = t[(n - 1) // 2: (n - 1) // 2 + len(m)]
    return tm, m


def at(t, y, when):
    return float(np.interp(when, t, y)) if t[0] <= when <= t[-1] else float("nan")


def measure(tag, period=0.1):
    s = read_series(tag + "_series.dat")
    t = s["t"]
    out = {}
    dmg = np.nonzero(s["Dfrac_dam"] > 0)[0]
    out["first_damage_t"] = float(t[dmg[0]]) if len(dmg) else float("nan")
    out["dfrac_037"] = at(t, s["Dfrac_dam"], 0.37)
    out["dfrac_044"] = at(t, s["Dfrac_dam"], 0.44)
    out["dfrac_end"] = float(s["Dfrac_dam"][-1])
    out["t_end"] = float(t[-1])
    tm, km = cycle_mean(t, s["KE_solid"], period)
    k = int(np.argmax(km))
    out["ke_mean_max"] = float(km[k])
    out["ke_mean_max_t"] = float(tm[k])
    out["ke_mean_at_1.6"] = at(tm, km, 1.6)
    tq, kq = tm[tm >= 0.6], km[tm >= 0.6]
    out["ke_mean_min_late"] = (float(np.min(kq)), float(tq[np.argmin(kq)])) if len(kq) else (float("nan"),) * 2
    td, kd = cycle_mean(t, s["KE_dam"], period)
    out["ke_dam_mean_max"] = float(np.max(kd))
    late = t >= 0.1
    e = s["Eel_solid"][late] if late.any() else s["Eel_solid"]
    out["eel_range"] = (float(np.percentile(e, 5)), float(np.percentile(e, 95)))
    early = t <= (out["first_damage_t"] if len(dmg) else t[-1])
    out["early_vm"] = float(np.max(s["vM_max_dam"][early]))
    out["vm_max"] = float(np.max(s["vM_max_dam"]))
    out["lost"] = int(s["atoms"][0] - s["atoms"][-1])
    out["opened_max"] = int(np.max(s["opened"]))
    w = s["W_ground"]
    scale = max(float(np.max(np.abs(w))), 1.0)
    out["balance_rel"] = float(np.max(np.abs(s["residual"])) / scale)
    efr = s["Efrac"]
    out["efrac_monotone"] = bool(np.all(np.diff(efr) >= -1e-9 * max(abs(efr[-1]), 1.0)))
    out["efrac_end"] = float(efr[-1])
    # site of the first damage: centroid of the damaged particles of the
    # first frame that has any (frames and series rows share the cadence)
    out["first_damage_site"] = (float("nan"), float("nan"))
    if len(dmg):
        for step, fr in read_dump(dump_path(tag)):
            hit = (fr["d_dsph_damage"] > 0) & (fr["type"] == 1)
            if hit.any():
                x, y = fr["x"][hit], fr["y"][hit]
                out["first_damage_site"] = (float(np.mean(x)), float(np.mean(y)))
                out["first_damage_n"] = int(hit.sum())
                r = region_of(x, y)
                out["first_damage_regions"] = {k: float(np.mean(r == k)) for k in REGIONS}
                break
    try:
        pk = read_peaks(tag + "_spectrum.dat")
        out["ke_peaks"] = [float(x) for x in pk[0]]
        out["eel_peaks"] = [float(x) for x in pk[1]]
    except (OSError, IndexError, ValueError):
        pass
    return out


def fmt(v):
    if isinstance(v, dict):
        return " ".join("{}:{}".format(k, fmt(x)) for k, x in v.items())
    if isinstance(v, (list, tuple)):
        return "(" + ", ".join(fmt(x) for x in v) + ")"
    if isinstance(v, float):
        if math.isnan(v):
            return "-"
        return "{:.4g}".format(v)
    return str(v)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tag", nargs="?", default="koyna")
    p.add_argument("--json", action="store_true")
    a = p.parse_args()
    m = measure(a.tag)
    if a.json:
        print(json.dumps(m))
        return
    for k, v in m.items():
        print("{:18s} {:>34s}   paper {}".format(k, fmt(v), fmt(PAPER[k]) if k in PAPER else ""))


if __name__ == "__main__":
    main()
