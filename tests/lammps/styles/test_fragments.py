"""compute dsph/fragments on a 24 x 8 block of steel_like particles (dx =
0.01 m, h = 1.25 dx, pair cutoff 2h = 2.5 dx) pre-cut with `set ...
d_dsph_damage`:

- intact: one fragment of all the mass, no free particle, every fragment
  ID 1 (the smallest atom ID), as compute cluster/atom gives;
- a cut of two fully damaged columns (the gap between the sides, 3 dx, is
  wider than 2h): two fragments of 9 x 8 and 13 x 8 particles, the 16 cut
  particles free; per-atom IDs equal an independent graph search over the
  dump here and compute cluster/atom of the intact particles;
- a cut of one column (gap 2 dx < 2h) leaves one fragment, two with
  `cutoff 0.015`; D = 0.5 in the cut connects by default (damage_max 1)
  and not with `damage_max 0.5`; periodic in x the two-column cut leaves
  one fragment; a serpentine body whose path crosses the rank boundaries
  four times is one fragment;
- 3 ranks give the counts and the per-atom IDs of 1 rank exactly, the
  masses to 1e-12 (the ranks sum them in another order: measured 3e-16);
- each keyword's bad value, a missing value, an unknown keyword and a
  cutoff beyond 2h stop with a message that names the command; each case
  put right runs.
All counts and masses are exact (compared to 1e-12 relative)."""

import os
import tempfile
from lmprun import run, thermo, check, rel
from dsph_inputs import SOLIDS

DX, M = 0.01, 7800.0 * 0.01 * 0.01    # spacing, particle mass (steel_like rho0 dx^2)
NX, NY = 24, 8

INPUT = """units si
dimension 2
boundary {bx} s p
atom_modify map array
processors {procs}
lattice sq 0.01 origin 0.5 0.5 0.0
region box block 0 {nx} 0 {ny} -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 {m}
reset_atom_ids sort yes
pair_style dsph/solid 0.01
pair_coeff * * {solids} steel_like
fix int all dsph/integrate
group cut empty
{cuts}
group intact subtract all cut
compute f all dsph/fragments {args}
compute cl intact cluster/atom 0.024
thermo_style custom step c_f[1] c_f[2] c_f[3] c_f[4]
thermo_modify format float %.17g
dump d all custom 1 frag.dump id x y d_dsph_damage c_f c_cl
dump_modify d sort id format float %.17g
timestep 1e-9
run 0
"""


def cut_lines(cuts):
    """`set` lines for (x0, x1, y0, y1, D) boxes in lattice units"""
    lines = []
    for k, (x0, x1, y0, y1, D) in enumerate(cuts):
        lines += ["region c{} block {} {} {} {} INF INF".format(k, x0, x1, y0, y1),
                  "group c{} region c{}".format(k, k),
                  "set group c{} d_dsph_damage {}".format(k, D),
                  "group cut union cut c{}".format(k)]
    return "\n".join(lines)


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    return [dict(zip(cols, (float(v) for v in l.split()))) for l in lines[k + 1:]]


def reference(rows, cut, damage_max, period_x):
    """per-atom smallest ID of the component, by a graph search here"""
    n = len(rows)
    bonds = [r["d_dsph_damage"] < damage_max for r in rows]
    label = [int(r["id"]) for r in rows]
    seen = [False] * n
    for s in range(n):
        if seen[s]:
            continue
        comp, stack = [s], [s]
        seen[s] = True
        while stack:
            i = stack.pop()
            if not bonds[i]:
                continue
            for j in range(n):
                if seen[j] or not bonds[j]:
                    continue
                dx = rows[i]["x"] - rows[j]["x"]
                if period_x:
                    dx -= period_x * round(dx / period_x)
                if dx * dx + (rows[i]["y"] - rows[j]["y"]) ** 2 < cut * cut:
                    seen[j] = True
                    comp.append(j)
                    stack.append(j)
        low = min(label[i] for i in comp)
        for i in comp:
            label[i] = low
    return label


def fragments(cuts=(), args="", bx="s", np=1, nx=NX, ny=NY):
    procs = "3 1 1" if np == 3 else "* * 1"
    d = tempfile.mkdtemp(prefix="dsph_frag_")
    out = run(INPUT.format(bx=bx, procs=procs, nx=nx, ny=ny, m=M, solids=SOLIDS, cuts=cut_lines(cuts),
                           args=args), np=np, cwd=d)
    row = thermo(out)[-1][-1]
    vec = [row["c_f[{}]".format(k)] for k in range(1, 5)]
    return vec, read_dump(os.path.join(d, "frag.dump")), out


def same(a, b):
    return all(x == y or rel(x, y) < 1e-12 for x, y in zip(a, b))


def check_ids(rows, what, damage_max=1.0, cut=2.5 * DX, period_x=0.0):
    ref = reference(rows, cut, damage_max, period_x)
    got = [int(r["c_f"]) for r in rows]
    bad = sum(1 for a, b in zip(got, ref) if a != b)
    check(bad == 0, "{}: per-atom fragment IDs equal the graph search here ({} of {} differ)".format(
        what, bad, len(rows)))


CUT2 = [(9, 11, "INF", "INF", 1.0)]     # columns at 9.5 and 10.5 dx
CUT1 = [(9, 10, "INF", "INF", 1.0)]     # the column at 9.5 dx

# --- intact ------------------------------------------------------------------
vec, rows, out = fragments()
check(same(vec, [1, NX * NY * M, 0, 0]), "intact: 1 fragment of mass {} and no free particle, got {}".format(
    NX * NY * M, vec), out)
check(all(r["c_f"] == 1 for r in rows), "intact: every fragment ID is 1")
check(all(r["c_f"] == r["c_cl"] for r in rows), "intact: fragment IDs equal compute cluster/atom's")

# --- two-column cut ----------------------------------------------------------
vec, rows, out = fragments(CUT2)
expect = [2, 13 * NY * M, 2 * NY, 2 * NY * M]
check(same(vec, expect), "cut of 2 columns: [2, 13*8 m, 16, 16 m] = {}, got {}".format(expect, vec), out)
check_ids(rows, "cut of 2 columns")
intact = [r for r in rows if r["d_dsph_damage"] < 1.0]
check(all(r["c_f"] == r["c_cl"] for r in intact),
      "cut of 2 columns: fragment IDs of the intact particles equal cluster/atom of the intact group")
check(all(r["c_f"] == r["id"] for r in rows if r["d_dsph_damage"] >= 1.0),
      "cut of 2 columns: a free particle's fragment ID is its own atom ID")
vec3, rows3, out = fragments(CUT2, np=3)
check(vec3[0::2] == vec[0::2] and same(vec3, vec),
      "cut of 2 columns, 3 ranks: the counts of 1 rank exactly, the masses to 1e-12 (summed in another "
      "order): {} vs {}".format(vec3, vec), out)
check([(r["id"], r["x"], r["y"], r["c_f"]) for r in rows3] == [(r["id"], r["x"], r["y"], r["c_f"]) for r in rows],
      "cut of 2 columns, 3 ranks: the same atom IDs, positions and fragment IDs as 1 rank")

# --- one-column cut: the sides 2 dx apart, within 2h -------------------------
vec, rows, out = fragments(CUT1)
check(same(vec, [1, 23 * NY * M, NY, NY * M]), "cut of 1 column (gap 2 dx < 2h): 1 fragment, 8 free, got {}".format(
    vec), out)
check_ids(rows, "cut of 1 column")
vec, rows, out = fragments(CUT1, args="cutoff 0.015")
check(same(vec, [2, 14 * NY * M, NY, NY * M]), "cut of 1 column, cutoff 1.5 dx: 2 fragments, got {}".format(vec), out)
check_ids(rows, "cut of 1 column, cutoff 1.5 dx", cut=0.015)

# --- partial damage and damage_max -------------------------------------------
HALF = [(9, 11, "INF", "INF", 0.5)]
vec, rows, out = fragments(HALF)
check(same(vec, [1, NX * NY * M, 0, 0]), "D = 0.5 in the cut, damage_max 1: 1 fragment, got {}".format(vec), out)
vec, rows, out = fragments(HALF, args="damage_max 0.5")
check(same(vec, [2, 13 * NY * M, 2 * NY, 2 * NY * M]), "D = 0.5 in the cut, damage_max 0.5: 2 fragments, got {}".format(
    vec), out)
check_ids(rows, "damage_max 0.5", damage_max=0.5)

# --- periodic in x: the cut does not separate --------------------------------
for np in (1, 3):
    vec, rows, out = fragments(CUT2, bx="p", np=np)
    check(same(vec, [1, 22 * NY * M, 2 * NY, 2 * NY * M]),
          "periodic x, {} rank(s): the 2-column cut leaves 1 fragment, got {}".format(np, vec), out)
    check_ids(rows, "periodic x, {} rank(s)".format(np), period_x=NX * DX)

# --- serpentine: one fragment whose path crosses the rank boundaries ---------
SNAKE = [(5, 7, 0, 9, 1.0), (11, 13, 3, 12, 1.0), (17, 19, 0, 9, 1.0)]
vecs = []
for np in (1, 3):
    vec, rows, out = fragments(SNAKE, np=np, ny=12)
    nfree = sum(1 for r in rows if r["d_dsph_damage"] >= 1.0)
    check(nfree == 3 * 2 * 9, "serpentine: 54 cut particles")
    check(same(vec, [1, (NX * 12 - nfree) * M, nfree, nfree * M]),
          "serpentine, {} rank(s): 1 fragment of the uncut mass, got {}".format(np, vec), out)
    check_ids(rows, "serpentine, {} rank(s)".format(np))
    vecs.append(vec)
check(vecs[0][0::2] == vecs[1][0::2] and same(vecs[0], vecs[1]), "serpentine: 3 ranks give the vector of 1")

# --- input errors --------------------------------------------------------------
def error_line(out):
    return next((l for l in out.splitlines() if l.startswith("ERROR")), "")


cases = [
    ("an unknown keyword", "damage 0.5", "damage_max 0.5",
     "Compute dsph/fragments: unknown keyword 'damage' (allowed: damage_max, cutoff)"),
    ("damage_max without a value", "damage_max", "damage_max 1",
     "Compute dsph/fragments: keyword damage_max needs a value"),
    ("damage_max not a number", "damage_max one", "damage_max 1.0",
     "Compute dsph/fragments: argument damage_max:"),
    ("damage_max above 1", "damage_max 1.5", "damage_max 0.99",
     "Compute dsph/fragments: damage_max must be > 0 and <= 1, got 1.5"),
    ("damage_max 0", "damage_max 0", "damage_max 0.01",
     "Compute dsph/fragments: damage_max must be > 0 and <= 1, got 0"),
    ("cutoff without a value", "cutoff", "cutoff 0.02",
     "Compute dsph/fragments: keyword cutoff needs a distance"),
    ("cutoff negative", "cutoff -0.01", "cutoff 0.015",
     "Compute dsph/fragments: cutoff must be > 0, got -0.01"),
    ("cutoff beyond 2h", "cutoff 0.03", "cutoff 0.0249",
     "Compute dsph/fragments: cutoff 0.03 is longer than the pair cutoff 2h = 0.025"),
]
for what, bad, good, text in cases:
    out = run(INPUT.format(bx="s", procs="* * 1", nx=NX, ny=NY, m=M, solids=SOLIDS, cuts="", args=bad),
              expect_fail=True)
    err = error_line(out)
    check(text in err, "{}: the error says '{}' ({})".format(what, text, err.strip()), out)
    vec, rows, out = fragments(args=good)
    check(vec[0] == 1, "{}, put right: runs and gives 1 fragment".format(what), out)
