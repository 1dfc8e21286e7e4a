#!/bin/bash
# Absorbing sides (fix dsph/absorb) against today's base (doc/validation/
# koyna.md, "Beyond the paper: absorbing sides and a smaller base"): the
# default reading, 1 s of shaking, the base narrowed from 142 m to 76 m with
# the ground layer along its sides (as the paper) and with absorbing sides,
# with the damaging dam and with an elastic one (its linear response), and
# a 48 m deep base; a time series every 2.5 ms (first damage time), dump
# frames every 10 ms. Outputs in runs/, tables in boundary_table.md, figures
# koyna_boundary.png and koyna_boundary_elastic.png.
#
#   bash boundary.sh            (24 runs, 840 s of loop CPU time in all)
#   bash boundary.sh --table    (tables and figures from the runs in runs/)
set -euo pipefail
cd "$(dirname "$0")"
. ./cases.sh
FINE="-var out_every 0.0025 -var dump_every 0.01"
CASES=()
for w in 142 110 90 76; do
  CASES+=("b_ground$w|base $w x 16 m, ground layer on the sides|$FINE -var base_w $w")
  CASES+=("b_absorb$w|base $w x 16 m, absorbing sides|$FINE -var base_w $w -var sides absorb")
done
# the noise floor: today's base with the ground velocity 1 % higher and lower
CASES+=("b_ground142_hi|ground velocity +1 %|$FINE -var A 5.05")
CASES+=("b_ground142_lo|ground velocity -1 %|$FINE -var A 4.95")
# the linear response: the same bases with an elastic dam (no damage)
for w in 142 110 90 76; do
  CASES+=("e_ground$w|elastic dam, base $w x 16 m, ground layer|$FINE -var base_w $w -var damage off")
  CASES+=("e_absorb$w|elastic dam, base $w x 16 m, absorbing sides|$FINE -var base_w $w -var sides absorb -var damage off")
done
# a deep base, whose layer carries waves sideways at 20 Hz
for w in 200 142 100; do
  CASES+=("e_d48_ground$w|elastic dam, base $w x 48 m, ground layer|$FINE -var base_w $w -var base_d 48 -var damage off")
  CASES+=("e_d48_absorb$w|elastic dam, base $w x 48 m, absorbing sides|$FINE -var base_w $w -var base_d 48 -var sides absorb -var damage off")
done
if [ "${1:-}" != "--table" ]; then
  run_cases boundary_runs.md "${CASES[@]}"
fi
B="-m dsph_analysis.koyna_boundary"   # PYTHONPATH from cases.sh
{
  echo "## Damaging dam (default reading), base 16 m deep"
  $PY $B --ref runs/b_ground142 runs/b_ground{142,110,90,76} runs/b_absorb{142,110,90,76} \
      "runs/b_ground142_hi=ground velocity +1 %" "runs/b_ground142_lo=ground velocity -1 %" \
      --plot koyna_boundary.png
  echo
  echo "## Elastic dam, base 16 m deep"
  $PY $B --ref runs/e_ground142 runs/e_ground{142,110,90,76} runs/e_absorb{142,110,90,76} \
      --plot koyna_boundary_elastic.png
  echo
  echo "## Elastic dam, base 48 m deep"
  $PY $B --ref runs/e_d48_ground200 runs/e_d48_ground{200,142,100} runs/e_d48_absorb{200,142,100}
} | tee boundary_table.md
