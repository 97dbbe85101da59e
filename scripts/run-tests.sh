#!/usr/bin/env bash
# Installs what is missing, builds augmap (Release, tests on) and runs the whole test suite
# offscreen; then (CI, issue 14) the suite under ASan + UBSan, the threaded tests under TSan and
# the fuzz smoke (scripts/run-sanitizers.sh; AUGMAP_FUZZ_SECONDS per fuzz target, default 30).
# AUGMAP_SANITIZERS=0 stops after the main suite (a quick local run).
# Budget (RELIABILITY.md "CI budget", measured on 2 cores): the whole script must stay well under
# 30 minutes from a clean clone with a cold ccache.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache (installed by install-deps) makes a rebuild of an unchanged file a cache hit, in any
# clone of the project: paths are hashed relative to the source tree.
export CCACHE_BASEDIR="$PWD"
start=$(date +%s)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DAUGMAP_BUILD_TESTS=ON \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build build
export QT_QPA_PLATFORM=offscreen
ctest --test-dir build --output-on-failure --timeout 600 -j "$(nproc)" -LE bench
echo "run-tests: main suite done in $(($(date +%s) - start)) s"
if [[ ${AUGMAP_SANITIZERS:-1} != 0 ]]; then
  JOBS=$(nproc) bash scripts/run-sanitizers.sh asan tsan fuzz
fi
echo "run-tests: all done in $(($(date +%s) - start)) s"
