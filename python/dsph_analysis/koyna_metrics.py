"""Measure the Koyna findings of one run of examples/koyna/koyna.in.

Usage (from examples/koyna, after a run):
  PYTHONPATH=../../python python3 -m dsph_analysis.koyna_metrics [TAG] [--json]

Reads TAG_series.dat, TAG.bin (or TAG.dump) and TAG_spectrum.dat (TAG defaults to koyna)
and prints, next to the paper's values (SPEC: Das & Cleary):
first damage time and site, damage fraction at 0.37 s, 0.44 s and at the
end, the cycle-mean kinetic energy maximum and its time, the elastic-energy
range, the early wave stress and the spectral peaks; and, for the second
pass over the readings (doc/validation/koyna.md): the elastic energy's share
in the base, the spectral power of the 10 and 20 Hz lines, the kinetic
energy against the rigid-body motion of the forcing, and the crack families
(damaged dam particles per region box) at the end of the run.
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
        "Evisc Efrac residual vM_max_dam vM_max_base atoms opened Efric vM_max_broken "
        "Evisc_dam Evisc_base Evisc_ground").split()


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


# crack families at the end of the run, boxes in the particles' initial
# positions (first dump frame; x downstream from the heel, y up from the dam
# base): the paper's first crack at the neck, its middle crack from the
# inclined downstream face, its late crack from the upstream heel along the
# dam-base interface; the crest above the neck is reported apart
FAMILIES = ("neck", "middle", "heel", "crest", "toe")
HEEL_Y = 8.0       # interface band: the lowest 8 m of the dam
HEEL_X = 35.0      # upstream half of the 70 m footprint
D_CRACKED = 0.5    # a particle counts as damaged when D > 0.5
FAMILY_MIN = 0.01  # a family is present when its damaged particles are >= 1 % of the dam's


def family_of(x, y):
    """neck: within 12 m of the neck; crest: above the neck; heel: y < 8 m and
    x < 35 m (upstream half of the interface band); toe: y < 8 m, x >= 35 m;
    middle: the rest of the lower dam (8 m <= y <= 66.5 m, outside the neck
    circle), which holds the downstream face below the neck"""
    r = np.full(len(x), "middle", dtype=object)
    r[y > NECK[1]] = "crest"
    r[(y < HEEL_Y) & (x >= HEEL_X)] = "toe"
    r[(y < HEEL_Y) & (x < HEEL_X)] = "heel"
    r[np.hypot(x - NECK[0], y - NECK[1]) < 12.0] = "neck"
    return r


def read_forcing(tag):
    """Forcing and masses from the run's log (TAG.log: koyna.in's 'KOYNA forcing'
    line), or None: per-component ground velocity amplitude [m/s], dam and base
    mass per metre [kg]"""
    try:
        with open(tag + ".log") as f:
            line = next(ln for ln in f if ln.startswith("KOYNA forcing:"))
    except (OSError, StopIteration):
        return None
    w = line.replace(",", " ").split()
    get = lambda key: w[w.index(key) + 1]
    kind, amp, freq, dx = get("kind"), float(get("amplitude")), float(get("f")), float(get("dx"))
    om = 2.0 * math.pi * freq
    v = {"velocity": amp, "acceleration": amp / om, "displacement": amp * om}.get(kind, float("nan"))
    n_dam, n_base = int(w[w.index("dam") - 1]), int(w[w.index("base", w.index("dam")) - 1])
    return {"v_amp": v, "kind": kind, "dx": dx,
            "m_dam": n_dam * 2400.0 * dx * dx, "m_base": n_base * 2900.0 * dx * dx}


def band_share(freq, psd, f0, half=1.0):
    """share of the spectral power (sum psd df over f > 0) within f0 +- half"""
    pos = freq > 0
    tot = float(np.sum(psd[pos]))
    sel = pos & (np.abs(freq - f0) <= half)
    return float(np.sum(psd[sel])) / tot if tot > 0 else float("nan")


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
    # elastic energy: share in the base, time mean over t >= 0.1 s (after the
    # first wave has crossed the scene)
    ed, eb = s["Eel_dam"][late], s["Eel_base"][late]
    out["eel_dam_mean"] = float(np.mean(ed))
    out["eel_base_mean"] = float(np.mean(eb))
    out["eel_base_share"] = float(np.mean(eb) / max(np.mean(ed + eb), 1e-300))
    out["resid_end_rel"] = float(s["residual"][-1] / scale)
    # kinetic energy against the rigid-body motion of the forcing: dam and
    # base moving with the ground, velocity a sin(wt) in x and in y, have the
    # cycle-mean kinetic energy 1/2 M a^2 (1/4 M a^2 per component)
    fo = read_forcing(tag)
    if fo is not None:
        a2 = fo["v_amp"] ** 2
        out["v_amp"] = fo["v_amp"]
        out["ke_rigid_mean"] = 0.5 * (fo["m_dam"] + fo["m_base"]) * a2
        out["ke_rigid_mean_dam"] = 0.5 * fo["m_dam"] * a2
        out["ke_over_rigid"] = out["ke_mean_max"] / out["ke_rigid_mean"]
        out["ke_dam_over_rigid"] = out["ke_dam_mean_max"] / out["ke_rigid_mean_dam"]
    try:
        sp = np.loadtxt(tag + "_spectrum.dat", comments="#", ndmin=2)
        out["spec_df"] = float(sp[1, 0] - sp[0, 0])
        for name, c in (("ke", 1), ("eel", 2)):
            for f0 in (10.0, 20.0):
                out["{}_band{:.0f}".format(name, f0)] = band_share(sp[:, 0], sp[:, c], f0)
    except (OSError, IndexError, ValueError):
        pass
    try:
        out.update(crack_families(tag))
    except (OSError, ValueError, StopIteration):
        pass
    try:
        pk = read_peaks(tag + "_spectrum.dat")
        out["ke_peaks"] = [float(x) for x in pk[0]]
        out["eel_peaks"] = [float(x) for x in pk[1]]
    except (OSError, IndexError, ValueError):
        pass
    return out


def crack_families(tag):
    """Damaged dam particles (D > 0.5) per family box at the end of the run, as
    shares of the dam's particles, and the first frame at which each family
    is present (share >= FAMILY_MIN)."""
    frames = read_dump(tag + ".dump")
    step0, fr0 = next(frames)
    dam = fr0["type"] == 1
    ids = fr0["id"][dam].astype(int)
    fam = dict(zip(ids, family_of(fr0["x"][dam], fr0["y"][dam])))
    n_dam = len(ids)
    onset = {k: float("nan") for k in FAMILIES}
    last = None
    s = read_series(tag + "_series.dat")
    times = s["t"]
    for k, (step, fr) in enumerate(frames, start=1):
        last = fr
        hit = (fr["type"] == 1) & (fr["d_dsph_damage"] > D_CRACKED)
        names = [fam.get(int(i), "") for i in fr["id"][hit]]
        t = float(times[k]) if k < len(times) else float("nan")
        for f in FAMILIES:
            if np.isnan(onset[f]) and names.count(f) >= FAMILY_MIN * n_dam:
                onset[f] = t
    out = {}
    if last is None:
        return out
    hit = (last["type"] == 1) & (last["d_dsph_damage"] > D_CRACKED)
    names = [fam.get(int(i), "") for i in last["id"][hit]]
    out["families"] = {f: names.count(f) / n_dam for f in FAMILIES}
    out["family_onset"] = onset
    out["cracked_end"] = len(names) / n_dam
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
