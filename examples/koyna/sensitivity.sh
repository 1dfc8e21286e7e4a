#!/bin/bash
# Model no more than the scene needs (doc/validation/koyna.md): the default
# reading under other modelling choices, 1 s of shaking each: resolution,
# base size, rigid base, velocity gradient, artificial stress. Plus the
# gravity transient without settling. Outputs in runs/, tables printed and
# written to sensitivity_table.md. Two runs at a time (JOBS=...).
#
#   bash sensitivity.sh            (about 20 min on 2 cores; dx 0.5 is most of it)
set -euo pipefail
cd "$(dirname "$0")"
. ./cases.sh
CASES=(
  "s_dx05|dx 0.5 m|-var dx 0.5 -var out_every 0.01"
  "s_default|default (dx 1 m, base 142 x 16 m, elastic, vgrad plain, no artificial stress)|"
  "s_base100x10|base 100 x 10 m|-var base_w 100 -var base_d 10"
  "s_base200x30|base 200 x 30 m|-var base_w 200 -var base_d 30"
  "s_rigid|rigid base|-var base rigid"
  "s_corrected|vgrad corrected|-var vgrad corrected"
  "s_art|artificial stress (eps 0.3, n 4)|-var art on"
)
run_cases sensitivity_table.md "${CASES[@]}"
# gravity: the transient of switching gravity on without settling
for s in 0.0 0.4; do
  $LMP -in koyna.in -var motion none -var tsettle $s -var tend 0.5 -var img_every 0 \
       -var tag runs/g_settle$s -log runs/g_settle$s.log > /dev/null
done
$PY - <<'PY' | tee -a sensitivity_table.md
import numpy as np
print()
print("| gravity only, 0.5 s | max dam KE [J] | max von Mises in the dam [MPa] | final von Mises [MPa] |")
print("| --- | --- | --- | --- |")
for s, label in (("0.0", "switched on at t = 0 (no settling)"), ("0.4", "after 0.4 s of damped settling")):
    d = np.loadtxt("runs/g_settle%s_series.dat" % s)
    print("| %s | %.3g | %.3g | %.3g |" % (label, d[:, 2].max(), d[:, 13].max() / 1e6, d[-1, 13] / 1e6))
PY
