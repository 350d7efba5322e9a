#!/usr/bin/env bash
# Installs libhamilton into a temporary prefix, builds the separate consumer
# project tests/consumer/ (the examples of apps/examples/) against the
# installed package, and runs its programs (and the installed Python
# package, when it was built). Reuses build/ (scripts/test.sh)
# when it exists.
set -euo pipefail
cd "$(dirname "$0")/../.."
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHAMILTON_WERROR=ON >/dev/null
fi
cmake --build build -j"$(nproc)" --target multibody-sim hamilton_api
cmake --install build --prefix "$prefix" >/dev/null
test -x "$prefix/bin/multibody-sim"
test -f "$prefix/include/libhamilton/hamilton/simulation.hpp"

cmake -S tests/consumer -B "$prefix/consumer-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" >/dev/null
cmake --build "$prefix/consumer-build" -j"$(nproc)"
ex="$prefix/consumer-build/examples"
"$ex/bowl_in_code" 0.5 0.001
"$ex/urdf_pd_control" models/urdf/double_pendulum.urdf joint1 0.5
"$ex/bowl_sweep" "$prefix/sweep.csv" 4
cat "$prefix/sweep.csv"
"$prefix/bin/multibody-sim" run models/bowl.yaml --quiet --duration 0.5
# The Python package, when built, imported from where it was installed.
if compgen -G "build/python/hamilton/_hamilton*.so" >/dev/null; then
  site=$(sed -n 's/^HAMILTON_PYTHON_INSTALL_DIR:STRING=//p' build/CMakeCache.txt)
  python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' build/CMakeCache.txt)
  bowl=$PWD/models/bowl.yaml
  (cd "$prefix" && PYTHONPATH="$prefix/$site" "$python" -c \
    "import hamilton; assert hamilton.__file__.startswith('$prefix'); print(hamilton.simulate('$bowl', duration=0.5).result)")
fi
echo "consumer: built and ran against the installed package"
