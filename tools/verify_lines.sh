#!/bin/bash
# Regression record for refactors: runs every example input with its
# defaults (1 rank) and a short Koyna run (settling + 0.2 s of shaking,
# 2 ranks), and writes into OUTDIR
#   <example>.<input>.verify   the VERIFY lines
#   <example>.<input>.thermo   the log without timing lines
#   koyna_series.dat           the Koyna time series (byte-comparable)
# Compare two records with: diff -r OLD NEW
#   bash tools/verify_lines.sh OUTDIR [LMP]
set -euo pipefail
out=$(realpath -m "${1:?usage: verify_lines.sh OUTDIR [LMP]}")
root=$(cd "$(dirname "$0")/.." && pwd)
lmp=$(realpath "${2:-$root/build/lmp}")
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/examples" "$root/potentials" "$root/data" "$work/"
for inp in "$work"/examples/*/in.*; do
  ex=$(basename "$(dirname "$inp")")
  name=$(basename "$inp"); name=${name#in.}
  [ "$ex" = rings ] && [ "$name" = image ] && continue    # picture of in.rings' output
  (cd "$(dirname "$inp")" && "$lmp" -in "$(basename "$inp")" -log none -echo none \
     > "$work/$ex.$name.out" 2>&1) || echo "FAILED $ex/$name" >> "$out/failed"
  grep '^VERIFY' "$work/$ex.$name.out" > "$out/$ex.$name.verify" || true
  grep -v -E 'Loop time|Performance|CPU use|%|MPI task|OpenMP|Total wall|Nlocal|Nghost|Neighs|FullNghs|Ave neighs|Neighbor list builds|Dangerous|Memory usage|Per MPI rank|Reading|CPU = |Total # of neighbors|WARNING|^[A-Za-z]+ +\|' \
     "$work/$ex.$name.out" > "$out/$ex.$name.thermo" || true
done
(cd "$work/examples/koyna" && mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in koyna.in \
   -var tend 0.2 -var img_every 0 -log none -echo none > "$work/koyna.out" 2>&1) \
  || echo "FAILED koyna" >> "$out/failed"
cp "$work/examples/koyna/koyna_series.dat" "$out/koyna_series.dat"
grep '^VERIFY' "$work/koyna.out" > "$out/koyna.verify" || true
echo "record in $out"
