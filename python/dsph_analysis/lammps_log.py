"""Timings and report lines of a LAMMPS log, shared by the benchmark
harness (bench/) and the Koyna comparisons (koyna_boundary)."""

import re


def parse_log(path):
    """All runs of a LAMMPS log: list of dicts with loop, procs, steps,
    natoms, sections, cpu, neighs; plus the SANITY/KOYNA lines."""
    runs, extra = [], []
    cur = None
    dt = None
    with open(path, errors="replace") as f:
        for line in f:
            m = re.match(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", line)
            if m:
                cur = dict(loop=float(m.group(1)), procs=int(m.group(2)), steps=int(m.group(3)),
                           natoms=int(m.group(4)), sec={}, cpu=None, neighs=None, dt=dt)
                runs.append(cur)
                continue
            m = re.match(r"timestep\s+(\S+)\s*$", line)   # the command as echoed, variables expanded
            if m:
                try:
                    dt = float(m.group(1))
                except ValueError:
                    pass
            if cur is None:
                if line.startswith("SANITY") or line.startswith("KOYNA"):
                    extra.append(line.strip())
                continue
            m = re.match(r"([\d.]+)% CPU use", line)
            if m:
                cur["cpu"] = float(m.group(1))
            m = re.match(r"(Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|\s*(\S+)\s*\|\s*(\S+)", line)
            if m:
                # columns: min | avg | max; 'Other' has only avg
                cur["sec"][m.group(1)] = float(m.group(3)) if m.group(1) != "Other" else float(m.group(2))
            m = re.match(r"Ave neighs/atom = (\S+)", line)
            if m:
                cur["neighs"] = float(m.group(1))
            if line.startswith("SANITY") or line.startswith("KOYNA"):
                extra.append(line.strip())
    return runs, extra
