#!/bin/bash
# Half (newton on / off) vs full neighbour list for pair_style dsph/solid:
# median over 3 repetitions of the SPH part of the step (LAMMPS' Pair +
# Neigh + Modify sections: the force pass is timed under Pair, the rate
# pass under Modify, since it runs in fix dsph/integrate's pre_force) and
# of the whole step (Loop time), one core, us per particle-step.
# Usage: bench/neighbor_list.sh [lmp] (default build/lmp), from the repo root.
set -euo pipefail
LMP=${1:-build/lmp}
cd "$(dirname "$0")"
LMP=$(cd .. && realpath "$LMP")
POT=$(realpath ../potentials/koyna.dsph)
IN=$(realpath in.block_bench)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cp "$LMP" "$TMP/lmp"          # a rebuild of build/ during the runs does not change the binary
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
# per-particle-step times of one log: SPH part, whole step, particles
times() {
  awk '/^Loop time of/{l=$4; s=$9; n=$12} /^Pair  /{p=$5} /^Neigh /{g=$5} /^Modify /{m=$5}
       END {printf "%.4f %.4f %d\n", (p+g+m)/(n*s)*1e6, l/(n*s)*1e6, n}' "$1"
}
echo "# 2D block 100 x 60 (6161 particles), basalt, 200 steps, artificial stress on; us per particle-step, median of 3"
echo "# list      newton   pair+neigh+modify   whole step"
for cfg in "half on" "half off" "full on"; do
  set -- $cfg
  for r in 1 2 3; do
    (cd "$TMP" && ./lmp -in "$IN" -screen none -var neigh $1 -var newton $2 -var steps 200 \
       -var pot "$POT" -nocite -log log.tmp >/dev/null)
    times "$TMP/log.tmp"
  done > "$TMP/times"
  printf "  %-9s %-8s %-19s %s\n" "$1" "$2" "$(cut -d' ' -f1 "$TMP/times" | median)" "$(cut -d' ' -f2 "$TMP/times" | median)"
done
