#!/usr/bin/env bash
# Valgrind memcheck on a short run of each scheme (docs/stability.md).
# Usage: scripts/valgrind.sh [BUILD_DIR]   (default build/, built already)
# Exits non-zero on the first memcheck error or leak.
set -euo pipefail
cd "$(dirname "$0")/.."
sim="${1:-build}/apps/multibody-sim/multibody-sim"
[[ -x "$sim" ]] || { echo "valgrind.sh: $sim not built" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
check() {
  local label=$1
  shift
  echo "== memcheck: $label"
  valgrind --tool=memcheck --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --quiet "$sim" run "$@" -q --out "$out/run.csv" --summary-json "$out/run.json"
}
for scheme in endpoint midpoint implicit cvode ida; do
  check "bowl, $scheme" models/bowl.yaml --scheme "$scheme" --duration 0.2
done
# Rigid bodies and a closed loop (dense LU), the sparse path (KLU, N = 10
# has 170 unknowns), step reduction, and a failing run (exit 3, summary written).
check "four-bar, endpoint" models/S4_fourbar.yaml --duration 0.05
check "chain N=10, sparse" models/S3_chain_N10.yaml --duration 0.02
check "pendulum dt 0.5, step reduction" models/S1_pendulum.yaml --dt 0.5 --duration 2 --step-reduction
set +e
check "pendulum dt 0.5, failing" models/S1_pendulum.yaml --dt 0.5 --duration 2
rc=$?
set -e
[[ $rc -eq 3 ]] || { echo "valgrind.sh: the failing run exited $rc, expected 3" >&2; exit 1; }
echo "valgrind: no errors"
