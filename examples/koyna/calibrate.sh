#!/bin/bash
# The calibration question (doc/validation/koyna.md): run koyna.in under
# each candidate reading of the paper's forcing for 1 s of shaking, then
# score the findings against the paper (dsph_analysis.koyna_calibration).
# Outputs go to runs/ (logs, series, spectra, dumps); the table is printed
# and written to calibration_table.md. Two runs at a time (JOBS=...).
#
#   bash calibrate.sh              (about 10 min on 2 cores)
set -euo pipefail
cd "$(dirname "$0")"
. ./cases.sh
# name | label | koyna.in variables
CASES=(
  "lit_m3|literal: acceleration 1.12 g, k per m3|-var reading literal -var kunits m3"
  "lit_cm3|literal: acceleration 1.12 g, k per cm3|-var reading literal -var kunits cm3"
  "v2_cm3|velocity 2 m/s, k per cm3|-var kind velocity -var A 2.0 -var kunits cm3"
  "v3_cm3|velocity 3 m/s, k per cm3|-var kind velocity -var A 3.0 -var kunits cm3"
  "v5_cm3|velocity 5 m/s, k per cm3|-var kind velocity -var A 5.0 -var kunits cm3"
  "v11_cm3|velocity 11 m/s, k per cm3|-var kind velocity -var A 11.0 -var kunits cm3"
  "v3_m3|velocity 3 m/s, k per m3|-var kind velocity -var A 3.0 -var kunits m3"
  "v4_m3|velocity 4 m/s, k per m3|-var kind velocity -var A 4.0 -var kunits m3"
  "v5_m3|velocity 5 m/s, k per m3 (default)|-var kind velocity -var A 5.0 -var kunits m3"
  "v6_m3|velocity 6 m/s, k per m3|-var kind velocity -var A 6.0 -var kunits m3"
  "v8_m3|velocity 8 m/s, k per m3|-var kind velocity -var A 8.0 -var kunits m3"
  "v11_m3|velocity 11 m/s, k per m3|-var kind velocity -var A 11.0 -var kunits m3"
  "a20g_m3|acceleration 20 g from rest (drift and amplitude 3.1 m/s), k per m3|-var kind acceleration -var A 196.1 -var kunits m3"
  "a32g_m3|acceleration 32 g from rest (drift and amplitude 5 m/s), k per m3|-var kind acceleration -var A 314.16 -var kunits m3"
  "d_m3|displacement 1.12 g/(2 pi f)^2 = 2.8 mm, k per m3|-var kind displacement -var A 0.0027833 -var kunits m3"
  "v5_m3_flaws|velocity 5 m/s, k per m3, Weibull flaws (seed 1)|-var kind velocity -var A 5.0 -var kunits m3 -var flaws 1"
)
run_cases calibration_table.md "${CASES[@]}"
