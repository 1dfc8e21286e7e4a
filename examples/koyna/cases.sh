# Sourced by calibrate.sh and sensitivity.sh: run_cases TABLE CASE... runs
# koyna.in once per CASE ("name|label|koyna.in variables") for TEND seconds
# of shaking, JOBS at a time, into runs/, then scores the runs against the
# paper (python -m dsph_analysis.koyna_calibration) into TABLE (and the screen).
# REUSE=1 keeps a case whose runs/NAME.log is complete (restart after a stop).
# SCORE=module scores with another module (default koyna_calibration).
LMP=${LMP:-../../build/lmp}
JOBS=${JOBS:-2}
TEND=${TEND:-1.0}
PY=${PY:-/usr/bin/python3}
REUSE=${REUSE:-0}
SCORE=${SCORE:-koyna_calibration}
# the analysis package of the source tree (python/dsph_analysis)
export PYTHONPATH=../../python${PYTHONPATH:+:$PYTHONPATH}

run_case() {
  IFS='|' read -r name label vars <<< "$1"
  eval "set -- $vars"
  if [ "$REUSE" = 1 ] && grep -q "^Total wall time" "runs/$name.log" 2>/dev/null; then
    echo "koyna: $name kept"
    return
  fi
  $LMP -in koyna.in -var tend "$TEND" -var img_every 0 -var tag "runs/$name" "$@" \
       -log "runs/$name.log" > /dev/null
  echo "koyna: $name done"
}

run_cases() {
  local table=$1
  shift
  mkdir -p runs
  export -f run_case
  export LMP TEND REUSE
  printf '%s\n' "$@" | xargs -P "$JOBS" -I{} bash -c 'run_case "$@"' _ {}
  local args=() c name label vars
  for c in "$@"; do
    IFS='|' read -r name label vars <<< "$c"
    args+=("runs/$name=$label")
  done
  $PY -m "dsph_analysis.$SCORE" "${args[@]}" | tee "$table"
}
