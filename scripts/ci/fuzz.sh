#!/usr/bin/env bash
# Builds only the libFuzzer targets of the model loaders (clang,
# -fsanitize=fuzzer,address) and runs each for a bounded time.
#
#   scripts/ci/fuzz.sh [SECONDS_PER_TARGET]     (default 60)
#
# The seed is fixed (FUZZ_SEED, default 1) so that a CI run explores the same
# inputs first and a failure reproduces; set FUZZ_SEED=0 for a random one.
#
# Run from the repository root after scripts/setup.sh. Seeds: the models in
# models/ and the regression inputs in fuzz/regressions/ (every crash the
# fuzzers found, kept so that it stays fixed). Each target first replays its
# regressions, then fuzzes. A crash, a leak, an input taking more than 10 s
# or an exception other than a ModelError fails the run; the input is left
# in build-fuzz/artifacts/.
set -euo pipefail

seconds="${1:-60}"
root="$(pwd)"
[ -f "${root}/fuzz/CMakeLists.txt" ] || { echo "fuzz.sh: run from the repository root" >&2; exit 2; }

# FUZZ_BUILD names a build directory already configured with
# HAMILTON_BUILD_FUZZERS=ON (CI's sanitizer build, .ci/run), so that the
# library is not compiled a second time; otherwise build-fuzz/ is configured.
if [ -n "${FUZZ_BUILD:-}" ]; then
  build="$(cd "${FUZZ_BUILD}" && pwd)"
  grep -q '^HAMILTON_BUILD_FUZZERS:BOOL=ON' "${build}/CMakeCache.txt" ||
    { echo "fuzz.sh: ${FUZZ_BUILD} is not configured with HAMILTON_BUILD_FUZZERS=ON" >&2; exit 2; }
else
  build="${root}/build-fuzz"
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S "${root}" -B "${build}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
    -DHAMILTON_BUILD_FUZZERS=ON -DHAMILTON_BUILD_TESTS=OFF -DHAMILTON_WERROR=ON >/dev/null
fi
cmake --build "${build}" -j2 --target fuzz_yaml_loader fuzz_urdf_loader

mkdir -p "${build}/artifacts"
run() {
  local target="$1" kind="$2"
  shift 2
  local corpus="${build}/corpus/${kind}"
  rm -rf "${corpus}"
  mkdir -p "${corpus}"
  cp "$@" "${corpus}/"
  echo "fuzz.sh: ${target}: regressions" >&2
  "${build}/fuzz/${target}" -runs=0 "${root}/fuzz/regressions/${kind}"
  echo "fuzz.sh: ${target}: ${seconds} s" >&2
  "${build}/fuzz/${target}" -seed="${FUZZ_SEED:-1}" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="${build}/artifacts/${target}-" \
    "${corpus}" "${root}/fuzz/regressions/${kind}"
}
start=$(date +%s)
# The long chains (S3_chain_N50, N200) only repeat S3_chain_N10's structure,
# and assembling their initial state takes seconds under AddressSanitizer.
seeds=()
for f in "${root}"/models/*.yaml; do
  case "$(basename "$f")" in S3_chain_N50.yaml | S3_chain_N200.yaml) ;; *) seeds+=("$f") ;; esac
done
# The two targets run at the same time (one core each); each writes its own
# log, shown whole when it fails and by its last lines when it passes.
run fuzz_yaml_loader yaml "${seeds[@]}" >"${build}/fuzz_yaml_loader.log" 2>&1 &
yaml_pid=$!
run fuzz_urdf_loader urdf "${root}"/models/urdf/*.urdf >"${build}/fuzz_urdf_loader.log" 2>&1 &
urdf_pid=$!
failed=0
for target in fuzz_yaml_loader:${yaml_pid} fuzz_urdf_loader:${urdf_pid}; do
  name="${target%%:*}"
  if wait "${target##*:}"; then
    tail -n 12 "${build}/${name}.log" >&2
  else
    cat "${build}/${name}.log" >&2
    echo "fuzz.sh: ${name} FAILED (input in ${build}/artifacts/)" >&2
    failed=1
  fi
done
[ "${failed}" = 0 ] || exit 1
echo "fuzz.sh: both targets ran clean for ${seconds} s each ($(($(date +%s) - start)) s of fuzzing)" >&2
