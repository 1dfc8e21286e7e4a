#!/bin/bash
# How much what runs on the other core slows each code down: the anchor
# block of run_bench.py (2D, 100 x 60 = 6161 particles, concrete, half-sine
# start, 1000 steps; and -var nx 300 -var ny 200, 60 501 particles, with
# BIG=1) with pair_style dsph/solid (loaded as a plugin), smd/ulsph and
# smd/tlsph in the same PLUGIN+MACHDYN executable, pinned to core 0, while
# core 1 is
#   idle     nothing
#   compute  a loop on a few scalars (no memory traffic)
#   memory   a copy between two 256 MB arrays, over and over (memory bandwidth)
# The loads and codes are interleaved (for each repeat: every load, every
# code), and each run's LAMMPS 'Loop time' is taken; the table gives the
# medians and the slowdown against idle.
# Usage: bench/neighbour_load.sh [plugin lmp] [dsphplugin.so], from the repo
# root after building (defaults: $DSPH_CACHE/lammps-plugin/bin/lmp and
# build/dsphplugin.so); REPEAT=N (default 3), BIG=1 for the larger block.
set -euo pipefail
CACHE=${DSPH_CACHE:-/var/cache/damage-sph}
PLMP=$(realpath "${1:-$CACHE/lammps-plugin/bin/lmp}")
SO=$(realpath "${2:-build/dsphplugin.so}")
REPEAT=${REPEAT:-3}
cd "$(dirname "$0")"
if [ "$(nproc)" -lt 2 ]; then echo "neighbour_load.sh: needs 2 cores" >&2; exit 1; fi
POT=$(realpath ../potentials/koyna.dsph)
TMP=$(mktemp -d)
LOADPID=
trap '[ -n "$LOADPID" ] && kill $LOADPID 2>/dev/null; rm -rf "$TMP"' EXIT
cp "$PLMP" "$TMP/lmp"
cp "$SO" "$TMP/dsphplugin.so"
if [ "${BIG:-0}" = 1 ]; then NX=300; NY=200; STEPS=100; else NX=100; NY=60; STEPS=1000; fi
common="-var nx $NX -var ny $NY -var steps $STEPS -var thermo $STEPS -var mat concrete"
declare -A IN ARGS
IN[dsph]=$(realpath in.block_bench);  ARGS[dsph]="$common -var pot $POT -var plugin yes -var plugin_so $TMP/dsphplugin.so"
IN[ulsph]=$(realpath in.ulsph_block); ARGS[ulsph]="$common"
IN[tlsph]=$(realpath in.tlsph_block); ARGS[tlsph]="$common"
start_load() {
  case $1 in
    idle) LOADPID= ;;
    compute) taskset -c 1 /usr/bin/python3 -c '
x = 1.0
while True:
    x = x * 1.0000001 + 1e-9' & LOADPID=$! ;;
    memory) taskset -c 1 /usr/bin/python3 -c '
import numpy as np
a = np.ones(32 * 1024 * 1024); b = np.empty_like(a)
while True:
    np.copyto(b, a); np.copyto(a, b)' & LOADPID=$! ;;
  esac
  sleep 1
}
stop_load() { if [ -n "$LOADPID" ]; then kill $LOADPID; wait $LOADPID 2>/dev/null || true; LOADPID=; fi; }
for r in $(seq "$REPEAT"); do
  for load in idle compute memory; do
    start_load $load
    for code in dsph ulsph tlsph; do
      (cd "$TMP" && taskset -c 0 ./lmp -in "${IN[$code]}" -screen none -nocite -log log.tmp ${ARGS[$code]} >/dev/null)
      awk '/^Loop time of/{t=$4} END {print t}' "$TMP/log.tmp" >> "$TMP/$code.$load"
    done
    stop_load
  done
done
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
N=$(( (NX + 1) * (NY + 1) ))
echo "# 2D block ${NX} x ${NY} ($N particles), $STEPS steps, core 0; core 1 idle / compute / memory; medians of $REPEAT"
echo "# code    idle_s   compute_s  memory_s  compute/idle  memory/idle  all runs (idle; compute; memory)"
for code in dsph ulsph tlsph; do
  i=$(median < "$TMP/$code.idle"); c=$(median < "$TMP/$code.compute"); m=$(median < "$TMP/$code.memory")
  printf "  %-7s %-8s %-10s %-9s %-13s %-12s %s; %s; %s\n" "$code" "$i" "$c" "$m" \
    "$(awk -v a="$c" -v b="$i" 'BEGIN{printf "%.3f", a/b}')" "$(awk -v a="$m" -v b="$i" 'BEGIN{printf "%.3f", a/b}')" \
    "$(paste -sd, "$TMP/$code.idle")" "$(paste -sd, "$TMP/$code.compute")" "$(paste -sd, "$TMP/$code.memory")"
done
