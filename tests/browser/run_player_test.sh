#!/usr/bin/env bash
# ctest browser_player: writes player pages and trajectories for the bowl,
# the four-bar, the UR5 (with its additions), the primitives gallery and a
# model whose names are markup, then checks them in headless Chromium
# (player_test.mjs). The screenshots land in WORK_DIR/screenshots (the
# README's are the four-bar's and the UR5's, copied from there).
#
#   run_player_test.sh MULTIBODY_SIM MODELS_DIR NODE_MODULES_DIR WORK_DIR
set -euo pipefail
sim=$1 models=$2 modules=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
if [ ! -x "${CHROMIUM:-/usr/bin/chromium}" ]; then
  echo "SKIPPED: no Chromium at ${CHROMIUM:-/usr/bin/chromium} (scripts/setup.sh installs Debian's chromium)"
  exit 77
fi
mkdir -p "$work"
cases=()
page() {  # NAME MODEL [run options]
  local name=$1 model=$2
  shift 2
  "$sim" run "$model" --quiet --html "$work/$name.html" --out "$work/$name.csv" "$@"
  cases+=("$name:$work/$name.html:$work/$name.csv")
}
page bowl "$models/bowl.yaml"
page fourbar "$models/S4_fourbar.yaml" --duration 4
page ur5 "$models/ur5_with_additions.yaml" --duration 2
page primitives "$models/visual_primitives.yaml"
page escape "$here/escape.yaml"
ls -l "$work"/*.html
node "$here/player_test.mjs" "$modules" "$work/screenshots" "${cases[@]}"
