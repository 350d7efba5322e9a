#!/usr/bin/env bash
# Reproduces the studies of docs/accuracy-cost.md, six models, each written
# to docs/accuracy-cost/<model>/ (study.csv, study_summary.txt, the plots).
# Run from the repo root after building (cmake --build build). All six took
# 21 minutes in one process at load 5-11 on the 2-core machine (bowl 8 s ...
# 50-rod chain 12 min, 2026-12-25). The reference is the order-4 endpoint
# step extrapolated: its --reference-dt sits where its error is far below
# the runs', above its round-off floor. The largest step sets the sample
# interval the errors are measured at (and CVODE/IDA's output interval):
# bowl 0.1 s, double pendulum and four-bar 0.04 s, UR5 0.02 s, so that the
# higher orders run their cheapest steps.
# Pass model names (bowl S2 S3 S3_50 S4 ur5) to run only some.
set -euo pipefail
sim=${MULTIBODY_SIM:-build/apps/multibody-sim/multibody-sim}
out=docs/accuracy-cost
common=(--repeat 3 --repeat-limit 2)
run() {
  local name=$1
  shift
  echo "== $name: $*"
  local t0=$SECONDS
  "$sim" --log-level warn study "$@" --out-dir "$out/$name" "${common[@]}"
  echo "== $name took $((SECONDS - t0)) s"
}
models=("$@")
[ ${#models[@]} -eq 0 ] && models=(bowl S2 S4 ur5 S3 S3_50)
for m in "${models[@]}"; do
  case $m in
    bowl) run bowl models/bowl.yaml --dt-range 0.1,0.0003 --reference-dt 0.0025 \
            --rtols 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10,1e-11,1e-12 ;;
    S2) run S2_double_pendulum models/S2_double_pendulum.yaml --duration 2 \
          --dt-range 0.04,0.000625 --reference-dt 0.00125 \
          --rtols 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10,1e-11 ;;
    S4) run S4_fourbar models/S4_fourbar.yaml --duration 2 --dt-range 0.04,0.000625 \
          --reference-dt 0.00125 --rtols 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10 ;;
    ur5) run ur5 models/urdf/ur5_robot.urdf --duration 1 --dt-range 0.02,0.0005 --reference-dt 0.001 \
           --rtols 1e-4,1e-5,1e-6,1e-7,1e-8,1e-9 ;;
    S3) run S3_chain_N10 models/S3_chain_N10.yaml --duration 1 --dt-range 0.01,0.000625 \
          --reference-dt 0.000625 --rtols 1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10 ;;
    # The 50-rod chain (the augmented step 3.5-4.6 ms per step): three step
    # sizes, and midpoint left out (it diverges on the chains).
    S3_50) run S3_chain_N50 models/S3_chain_N50.yaml --duration 1 --dt-range 0.005,0.00125 \
          --reference-dt 0.00125 --rtols 1e-4,1e-5,1e-6,1e-7,1e-8 \
          --schemes endpoint,endpoint-o4,endpoint-o6,endpoint-o8,endpoint-adaptive,endpoint-reduced,endpoint-o4-reduced,endpoint-o6-reduced,endpoint-o8-reduced,endpoint-adaptive-reduced,cvode,cvode-bdf,ida ;;
    *) echo "unknown model '$m' (bowl S2 S3 S3_50 S4 ur5)" >&2; exit 2 ;;
  esac
done
