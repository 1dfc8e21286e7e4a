#!/bin/bash
# The main result, checked in full: runs the default Koyna case (koyna.in
# as README command 1 runs it, 2.5 s of shaking, 2 ranks, no images) in a
# temporary copy of the example and compares its findings with the numbers
# documented in doc/validation/koyna.md, each with its tolerance. Not a
# test (about 20-60 s of run time); lammps.koyna holds the first 0.3 s in CI.
#
#   bash tools/koyna_check.sh [LMP]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
lmp=$(realpath "${1:-$root/build/lmp}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/examples" "$root/potentials" "$root/data" "$work/"
cd "$work/examples/koyna"
mpirun --allow-run-as-root --oversubscribe -np 2 "$lmp" -in koyna.in -var img_every 0 \
  -log log.check > /dev/null
PYTHONPATH="$root/python" /usr/bin/python3 - <<'EOF'
import sys

import numpy as np

from dsph_analysis import koyna_metrics, koyna_odds

m = koyna_metrics.measure("koyna")
m.update(koyna_odds.measure_run(".", 1.0, tag="koyna"))
# documented in doc/validation/koyna.md ("Findings of the default run")
# and damage.md 5.1: value, tolerance, kind (abs or rel)
DOC = [
    ("first damage [s]", m["first_damage_t"], 0.09, 0.01, "abs"),
    ("crest detached [s]", m["detach_t"], 0.15, 0.02, "abs"),
    ("damage fraction at 0.37 s", m["dfrac_037"], 0.0245, 0.02, "rel"),
    ("damage fraction at 0.44 s", m["dfrac_044"], 0.0245, 0.02, "rel"),
    ("damage fraction at the end", m["dfrac_end"], 0.0245, 0.02, "rel"),
    ("KE cycle-mean maximum [J]", m["ke_mean_max"], 7.39e8, 0.02, "rel"),
    ("its time [s]", m["ke_mean_max_t"], 0.17, 0.01, "abs"),
    ("fracture energy at the end [J]", m["efrac_end"], 1.83e8, 0.02, "rel"),
    ("largest energy residual / ground work", m["balance_rel"], 0.0, 5e-4, "abs"),
]
bad = 0
for name, got, want, tol, kind in DOC:
    err = abs(got - want) if kind == "abs" else abs(got - want) / abs(want)
    ok = err <= tol
    bad += not ok
    print("{:4s} {:40s} {:>12.5g}   documented {:.5g} (tolerance {} {})".format(
        "ok" if ok else "FAIL", name, got, want, tol, "" if kind == "abs" else "relative"))
site = np.array(m["first_damage_site"])
near = float(np.hypot(*(site - np.array([19.25, 66.5]))))
ok = near < 12.0
bad += not ok
print("{:4s} {:40s} {:>12.4g}   documented (17.8, 66.2), within 12 m of the neck".format(
    "ok" if ok else "FAIL", "first damage: distance to the neck [m]", near))
sys.exit(1 if bad else 0)
EOF
