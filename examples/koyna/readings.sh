#!/bin/bash
# Second pass over the Koyna readings (doc/validation/koyna.md, "Second pass:
# readings not tried before"): the default reading under readings not tried
# before (deeper base, the 45 degree amplitude as the resultant, artificial
# viscosity, the corrected formulation, explicit flaws), 2.5 s of shaking
# each (TEND=...), scored against the paper's goal by
# dsph_analysis.koyna_readings into readings_table.md. Flaw seeds: a scan of
# seeds 1-8 over 0.5 s of shaking (runs/readings_seed_scan.md), then the two
# seeds with the largest damage fraction at 0.44 s over the full time. Outputs in runs/; REUSE=1 keeps finished runs (restart).
#
#   bash readings.sh               (about 45 min on 2 cores shared with other jobs)
set -euo pipefail
cd "$(dirname "$0")"
TEND=${TEND:-2.5}
. ./cases.sh
export SCORE=koyna_readings
CASES=(
  "r_base64|base 142 x 64 m|-var base_d 64"
  "r_base48|base 142 x 48 m|-var base_d 48"
  "r_base32|base 142 x 32 m|-var base_d 32"
  "r_default|default (5 m/s per component, base 142 x 16 m, visc 1/1, plain, vgrad adjoint)|"
  "r_A3536|resultant 5 m/s: 3.536 m/s per component|-var A 3.536"
  "r_visc05|artificial viscosity alpha 0.5, beta 0.5|-var visc_a 0.5 -var visc_b 0.5"
  "r_visc2|artificial viscosity alpha 2, beta 2|-var visc_a 2.0 -var visc_b 2.0"
  "r_visc10|artificial viscosity alpha 1, beta 0|-var visc_a 1.0 -var visc_b 0.0"
  "r_corr|formulation corrected|-var form corrected"
  "r_base76|base 142 x 76 m (shear layer resonance c_s/4H = 10 Hz)|-var base_d 76"
  "r_b64_A3536|base 142 x 64 m, resultant 5 m/s (3.536 m/s per component)|-var base_d 64 -var A 3.536"
)
run_cases runs/readings_main.md "${CASES[@]}" > /dev/null
# flaw seeds: short scan, then the outliers and the median seed in full
SCAN=()
for s in $(seq 1 8); do SCAN+=("scan_f$s|flaws seed $s|-var flaws $s"); done
(TEND=0.5; run_cases runs/readings_seed_scan.md "${SCAN[@]}" > /dev/null)
mapfile -t PICK < <($PY - <<'PY'
import numpy as np
d = []
for s in range(1, 9):
    a = np.loadtxt("runs/scan_f%d_series.dat" % s, ndmin=2)
    d.append((float(np.interp(0.44, a[:, 0], a[:, 1])), s))
d.sort()
for D, s in (d[-1], d[-2]):
    print(s)
PY
)
for s in "${PICK[@]}"; do CASES+=("r_flaws$s|explicit flaws, seed $s|-var flaws $s"); done
run_cases readings_table.md "${CASES[@]}"
