#!/usr/bin/env bash
# Regenerates the plots of docs/stability.md from the hard cases' series.
# Usage: docs/stability/make_plots.sh [BUILD_DIR] [--full]
#   runs the hard cases with HAMILTON_STABILITY_SERIES_DIR set (full length
#   with --full), then gnuplot; writes docs/stability/*.png.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
series=$(mktemp -d)
trap 'rm -rf "$series"' EXIT
export HAMILTON_STABILITY_SERIES_DIR="$series"
[[ "${2:-}" == "--full" ]] && export HAMILTON_STABILITY_FULL=1
"$build/tests/hard_cases/test_hard_cases" --gtest_filter='*Bowl*:*Chaotic*' | grep '^\[stability\]'
"$build/tests/hard_cases/test_hard_cases_long" | grep '^\[stability\]'
cd docs/stability
gnuplot -e "dir='$series'" plots.gp
