#!/usr/bin/env bash
# One command: install what is missing, build (Release, in build/), and run a
# model (the paper's bowl by default). Extra arguments go to `multibody-sim run`.
#   scripts/run.sh                                   # models/bowl.yaml
#   scripts/run.sh models/bowl.yaml --scheme midpoint --out bowl.csv
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target multibody-sim >/dev/null
model=models/bowl.yaml
if [ $# -gt 0 ] && [[ "$1" != -* ]]; then model=$1; shift; fi
exec build/apps/multibody-sim/multibody-sim run "$model" "$@"
