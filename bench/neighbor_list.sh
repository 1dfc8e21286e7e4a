#!/bin/bash
# Half (newton on / off) vs full neighbour list for pair_style dsph/solid:
# median over 3 repetitions of the SPH part of the step (LAMMPS' Pair +
# Neigh + Modify sections: the force pass is timed under Pair, the rate
# pass under Modify, since it runs in fix dsph/integrate's pre_force) and
# of the whole step (Loop time), one core, us per particle-step; the
# three layouts interleaved (A B C A B C A B C).
# Usage: bench/neighbor_list.sh [lmp] (default build/lmp), from the repo root;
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
# per-particle-step times of one log: SPH part, whole step, particles
times() {
  awk '/^Loop time of/{l=$4; s=$9; n=$12} /^Pair  /{p=$5} /^Neigh /{g=$5} /^Modify /{m=$5}
       END {printf "%.4f %.4f %d\n", (p+g+m)/(n*s)*1e6, l/(n*s)*1e6, n}' "$1"
}
echo "# 2D block 100 x 60 (6161 particles), basalt, $STEPS steps, artificial stress on; us per particle-step, median of 3"
echo "# list      newton   pair+neigh+modify   whole step"
cfgs=("half on" "half off" "full on")
for r in 1 2 3; do
  for i in 0 1 2; do
    set -- ${cfgs[$i]}
    (cd "$TMP" && ./lmp -in "$IN" -screen none -var neigh $1 -var newton $2 -var steps $STEPS \
       -var thermo $STEPS -var pot "$POT" -nocite -log log.tmp >/dev/null)
    times "$TMP/log.tmp" >> "$TMP/times.$i"
  done
done
for i in 0 1 2; do
  set -- ${cfgs[$i]}
  printf "  %-9s %-8s %-19s %s\n" "$1" "$2" "$(cut -d' ' -f1 "$TMP/times.$i" | median)" "$(cut -d' ' -f2 "$TMP/times.$i" | median)"
done
