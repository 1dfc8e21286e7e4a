"""A notched bar pulled apart (examples/notch/in.notch) cracks at the notch
and separates without stopping the run. The density band is tight (0.9 to
1.1), so the opened crack faces leave it: the blow-up guard must tell them
from a numerical failure. Checks, on the final positions: the run reached
its end time; opened particles were counted; the intact material (D < 1)
of the two grips lies in different pieces (no intact pair within the
kernel support 2h links them; fully damaged debris, which carries no
tension, may lie between them), with a gap wider than 2h; the intact particles kept their density
within 1e-3 of rho0; the crack starts at the notch: the fully damaged
particles include the whole ligament below the notch tip."""

import os
import tempfile

from lmprun import run, check, fail, SOURCE_DIR

EXAMPLE = os.path.join(SOURCE_DIR, "examples", "notch", "in.notch")
POT = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
DX, H2 = 0.01, 2 * 1.25 * 0.01
NX, NY, DEPTH = 40, 20, 6

tmp = tempfile.mkdtemp(prefix="dsph_notch_")
out = run(EXAMPLE, cwd=tmp, variables={"pot": POT})
end = [l for l in out.splitlines() if l.startswith("NOTCH end")]
check(len(end) == 1 and "t = 0.01 s" in end[0], "the run reached its end time: " + (end[0] if end else "-"), out)
opened = int(float(end[0].split("opened")[1].split(",")[0]))
check(opened > 0, "opened crack particles counted: {}".format(opened))

rows = []
with open(os.path.join(tmp, "notch_final.dump")) as f:
    lines = f.read().splitlines()
names = lines[8].split()[2:]
for l in lines[9:]:
    rows.append(dict(zip(names, map(float, l.split()))))
# the grips: the first and last three columns of the initial bar, told
# apart by their velocity (they move at -1 and +1 m/s)
left = [i for i, r in enumerate(rows) if r["vx"] < -0.99 and r["d_dsph_damage"] < 1.0]
right = [i for i, r in enumerate(rows) if r["vx"] > 0.99 and r["d_dsph_damage"] < 1.0]
if not left or not right:
    fail("grips not found in the final dump")

# pieces: connected components of the graph with edges r < 2h
n = len(rows)
parent = list(range(n))


def find(a):
    while parent[a] != a:
        parent[a] = parent[parent[a]]
        a = parent[a]
    return a


cell = {}
for i, r in enumerate(rows):
    if r["d_dsph_damage"] >= 1.0:
        continue
    cell.setdefault((int(r["x"] // H2), int(r["y"] // H2)), []).append(i)
gap = float("inf")
for (cx, cy), members in cell.items():
    for dxc in (-1, 0, 1):
        for dyc in (-1, 0, 1):
            for j in cell.get((cx + dxc, cy + dyc), []):
                for i in members:
                    if i < j:
                        d2 = (rows[i]["x"] - rows[j]["x"]) ** 2 + (rows[i]["y"] - rows[j]["y"]) ** 2
                        if d2 < H2 * H2:
                            parent[find(i)] = find(j)
pl, pr = find(left[0]), find(right[0])
check(pl != pr, "the grips' intact material is in two pieces (no pair within 2h = {} m links them)".format(H2))
intact_ids = [i for i in range(n) if rows[i]["d_dsph_damage"] < 1.0]
piece_l = [i for i in intact_ids if find(i) == pl]
piece_r = [i for i in intact_ids if find(i) == pr]
gap = min(((rows[i]["x"] - rows[j]["x"]) ** 2 + (rows[i]["y"] - rows[j]["y"]) ** 2) ** 0.5
          for i in piece_l for j in piece_r)
check(gap > H2, "gap between the two intact pieces {:.4f} m > 2h".format(gap))

intact = [r for r in rows if r["d_dsph_damage"] < 1.0]
dev = max(abs(r["d_dsph_rho"] / 2400.0 - 1.0) for r in intact)
check(dev < 1e-3, "intact particles keep rho/rho0 within 1e-3 (max deviation {:.2e})".format(dev))

# the ligament below the notch tip: rows 0 .. NY-DEPTH-1; in each row a
# fully damaged particle within 3 dx of mid-length (particles that have moved
# are compared at their current x, the crack faces move by v t = 1 cm)
mid = NX / 2 * DX
for row in range(NY - DEPTH):
    y = (row + 0.5) * DX
    hit = [r for r in rows if abs(r["y"] - y) < 0.6 * DX and abs(r["x"] - mid) < 4 * DX
           and r["d_dsph_damage"] >= 1.0]
    if not hit:
        fail("no fully damaged particle near the notch plane in row {} (y = {:.3f} m)".format(row, y))
check(True, "the fully damaged zone crosses the whole ligament below the notch ({} rows)".format(NY - DEPTH))
