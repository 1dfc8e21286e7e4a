#!/bin/bash
# Cost of the damage model: the same elastic block (loading far below the
# damage threshold) as a damage-resistant material (basalt: no damage work)
# and as a Grady-Kipp material (concrete: one eigen decomposition per
# particle and step for the effective strain). Median of 3, one core, us
# per particle-step of the SPH part (LAMMPS' Pair + Neigh + Modify: the
# rate pass, where the damage rate is computed, runs in fix
# dsph/integrate's pre_force and is timed under Modify) and of the whole
# step (Loop time); the two materials interleaved.
# Usage: bench/damage_cost.sh [lmp] (default build/lmp), from the repo root;
# STEPS=N in the environment for another run length (default 1000).
set -euo pipefail
LMP=${1:-build/lmp}
STEPS=${STEPS:-1000}
cd "$(dirname "$0")"
LMP=$(cd .. && realpath "$LMP")
POT=$(realpath ../potentials/koyna.dsph)
IN=$(realpath in.block_bench)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cp "$LMP" "$TMP/lmp"          # a rebuild of build/ during the runs does not change the binary
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
times() {
  awk '/^Loop time of/{l=$4; s=$9; n=$12} /^Pair  /{p=$5} /^Neigh /{g=$5} /^Modify /{m=$5}
       END {printf "%.4f %.4f %d\n", (p+g+m)/(n*s)*1e6, l/(n*s)*1e6, n}' "$1"
}
echo "# 2D block 100 x 60 (6161 particles), $STEPS steps, artificial stress on; us per particle-step, median of 3"
echo "# material   pair+neigh+modify   whole step"
# interleaved: basalt concrete basalt concrete ...
for r in 1 2 3; do
  for mat in basalt concrete; do
    (cd "$TMP" && ./lmp -in "$IN" -screen none -var mat $mat -var steps $STEPS \
       -var thermo $STEPS -var pot "$POT" -nocite -log log.tmp >/dev/null)
    times "$TMP/log.tmp" >> "$TMP/times.$mat"
  done
done
for mat in basalt concrete; do
  printf "  %-10s %-19s %s\n" "$mat" "$(cut -d' ' -f1 "$TMP/times.$mat" | median)" "$(cut -d' ' -f2 "$TMP/times.$mat" | median)"
done
