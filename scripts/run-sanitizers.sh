#!/bin/bash
# Builds and runs the test suite under sanitizers (issue 14):
#   build-asan: ASan + UBSan (gcc, -O1), every test executable, run with ctest (leaks reported,
#               except Qt's own: tests/sanitizers/lsan.supp).
#   build-tsan: TSan, the tests whose code runs threads (mapper worker, session controller,
#               particle filter thread pool, pipeline).
# Only test targets are built (no benches, no packages). Usage:
#   scripts/run-sanitizers.sh [asan|tsan|all]      (default all; JOBS=2)
# Exit code: 0 when every sanitized test passed.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
what=${1:-all}
jobs=${JOBS:-2}
launcher=()
if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

# configure <dir> <sanitizer flags>
configure() {
    cmake -S . -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
        -DCMAKE_CXX_FLAGS="$2 -fno-omit-frame-pointer" \
        -DCMAKE_EXE_LINKER_FLAGS="$2" -DCMAKE_SHARED_LINKER_FLAGS="$2" \
        -DAUGMAP_BUILD_TESTS=ON -DAUGMAP_BUILD_APP=ON "${launcher[@]}" >/dev/null
}

# The executables of the tests matching ctest's selection "$@" in build folder $1.
test_targets() {
    local dir=$1
    shift
    ctest --test-dir "$dir" --show-only=json-v1 "$@" |
        python3 -c 'import json, os, sys
names = set()
for t in json.load(sys.stdin)["tests"]:
    cmd = t.get("command") or []
    if cmd: names.add(os.path.basename(cmd[0]))
print(" ".join(sorted(n for n in names if n.startswith("tst_"))))'
}

status=0
start=$(date +%s)
if [[ $what == asan || $what == all ]]; then
    configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=undefined"
    # shellcheck disable=SC2046
    cmake --build build-asan -j"$jobs" --target augmap-cli $(test_targets build-asan -LE "bench|packaging|memcheck|fuzz")
    echo "run-sanitizers: asan build $(($(date +%s) - start)) s"
    ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0 \
    LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    QT_QPA_PLATFORM=offscreen \
        ctest --test-dir build-asan -LE "bench|packaging|memcheck|fuzz" -j"$jobs" \
        --output-on-failure --timeout 600 || status=1
    echo "run-sanitizers: asan done $(($(date +%s) - start)) s"
fi
if [[ $what == tsan || $what == all ]]; then
    t0=$(date +%s)
    configure build-tsan "-fsanitize=thread"
    sel=(-R "tst_mapper_worker|tst_session_controller|tst_rbpf_mapper|tst_pipeline")
    # shellcheck disable=SC2046
    cmake --build build-tsan -j"$jobs" --target $(test_targets build-tsan "${sel[@]}")
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp" \
    QT_QPA_PLATFORM=offscreen \
        ctest --test-dir build-tsan "${sel[@]}" -j"$jobs" --output-on-failure --timeout 600 ||
        status=1
    echo "run-sanitizers: tsan done $(($(date +%s) - t0)) s"
fi
exit $status
