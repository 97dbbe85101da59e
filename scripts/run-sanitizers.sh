#!/bin/bash
# The sanitizer and fuzz stages of CI (issue 14), run by scripts/run-tests.sh after the main
# suite, or alone:
#   scripts/run-sanitizers.sh [asan] [tsan] [fuzz]      (default: all three, in that order)
#   build-asan  clang, ASan + UBSan (-O1), the engine also instrumented for libFuzzer
#               (tests/sanitizers/sanitizers.cmake): one folder, one compile of every library,
#               for both
#       asan    the tests labelled ASAN_LABELS (default "engine|cli": the engine's suites and
#               augmap-cli driven as a user would; ASAN_LABELS=all: the whole suite but benches,
#               packaging, memcheck and fuzz), only their executables built, run with leaks
#               reported (Qt's own suppressed: tests/sanitizers/lsan.supp; never detect_leaks=0)
#       fuzz    the libFuzzer targets of tests/fuzz, ctest -L fuzz: AUGMAP_FUZZ_SECONDS each
#               (default 30), JOBS at a time
#   build-tsan  clang, TSan (-O1): only the tests whose code runs threads (TSAN_TESTS, a ctest
#               regex; default the engine's: live source, pipeline, particle filter thread pool;
#               the app's worker / session controller tests add the Qt core library to the build)
#               and what they link
# ccache is used when installed (CCACHE_BASEDIR: the source tree, as in run-tests.sh).
# Exit code: 0 when every stage run passed. Each stage prints its wall time.
#
# Measured cost on the shared 2-core machine (2026-12-18, RELIABILITY.md "CI budget" has the
# commands and the load): see there; the stages are sized so that .ci/run as a whole stays
# under 25 minutes on 2 cores with a cold ccache.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
stages=("$@")
[[ ${#stages[@]} -gt 0 ]] || stages=(asan tsan fuzz)
jobs=${JOBS:-2}
fuzz_seconds=${AUGMAP_FUZZ_SECONDS:-30}
ASAN_LABELS=${ASAN_LABELS:-engine|cli}
TSAN_TESTS=${TSAN_TESTS:-tst_live_source|tst_pipeline|tst_rbpf_mapper}
launcher=()
if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
for c in clang clang++; do
    command -v "$c" >/dev/null || { echo "run-sanitizers: $c not found (scripts/install-deps.sh)" >&2; exit 1; }
done

# configure <dir> <cmake options...>
configure() {
    local dir=$1
    shift
    CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
        -DAUGMAP_BUILD_TESTS=ON -DAUGMAP_BUILD_APP=ON "${launcher[@]}" "$@" >/dev/null
}

# The build targets behind the tests ctest selects with "$@" in folder $1: a test named like a
# target runs it; tst_edit_run_* run tst_edit_runs, qml_* tst_qml_runner, the node and python
# driven rosbridge / ROS 1 tests augmap-cli (and ros1_test_helper).
test_targets() {
    local dir=$1
    shift
    ctest --test-dir "$dir" --show-only=json-v1 "$@" | python3 -c '
import json, re, subprocess, sys
graph = subprocess.run(["ninja", "-C", sys.argv[1], "-t", "targets", "all"], check=True,
                       capture_output=True, text=True).stdout
phony = {m.group(1) for m in re.finditer(r"^([A-Za-z0-9_+-]+): phony$", graph, re.M)}
helpers = [(r"tst_edit_run_", ["tst_edit_runs"]), (r"qml_", ["tst_qml_runner"]),
           (r"tst_rosbridge_", ["augmap-cli"]), (r"tst_ros1_", ["augmap-cli", "ros1_test_helper"])]
out = set()
for t in json.load(sys.stdin)["tests"]:
    name = t["name"]
    if name in phony:
        out.add(name)
    for prefix, targets in helpers:
        if name.startswith(prefix):
            out.update(x for x in targets if x in phony)
print(" ".join(sorted(out)))' "$dir"
}

# Qt Test's own watchdog (5 min per test function) scaled like ctest's timeouts: under ASan on a
# loaded machine tst_simulator's every-scenario run took 4.6 min and was killed by it.
qt_function_ms=${QTEST_FUNCTION_TIMEOUT:-1500000}
elapsed() { echo $(($(date +%s) - $1)); }
status=0
asan_env=(ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=0
    "LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 QT_QPA_PLATFORM=offscreen
    "QTEST_FUNCTION_TIMEOUT=$qt_function_ms")
for stage in "${stages[@]}"; do
    t0=$(date +%s)
    case $stage in
    asan)
        configure build-asan -DAUGMAP_BUILD_FUZZERS=ON -DAUGMAP_FUZZ_SECONDS="$fuzz_seconds"
        # The layering probes (tests/layering) compile headers, they run no engine code.
        if [[ $ASAN_LABELS == all ]]; then
            sel=(-LE "bench|packaging|memcheck|fuzz" -E "^engine_(layering|internal_headers)$")
        else
            sel=(-L "$ASAN_LABELS" -LE "bench|packaging|memcheck|fuzz"
                -E "^engine_(layering|internal_headers)$")
        fi
        # shellcheck disable=SC2046
        cmake --build build-asan -j"$jobs" --target $(test_targets build-asan "${sel[@]}")
        echo "run-sanitizers: asan build $(elapsed "$t0") s"
        env "${asan_env[@]}" ctest --test-dir build-asan "${sel[@]}" -j"$jobs" \
            --output-on-failure --timeout 900 || status=1
        ;;
    fuzz)
        configure build-asan -DAUGMAP_BUILD_FUZZERS=ON -DAUGMAP_FUZZ_SECONDS="$fuzz_seconds"
        cmake --build build-asan -j"$jobs" --target fuzzers
        echo "run-sanitizers: fuzz build $(elapsed "$t0") s"
        ctest --test-dir build-asan -L fuzz -j"$jobs" --output-on-failure || status=1
        ;;
    tsan)
        configure build-tsan -DAUGMAP_SANITIZE=thread
        sel=(-R "^($TSAN_TESTS)\$")
        # shellcheck disable=SC2046
        cmake --build build-tsan -j"$jobs" --target $(test_targets build-tsan "${sel[@]}")
        echo "run-sanitizers: tsan build $(elapsed "$t0") s"
        TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/sanitizers/tsan.supp" \
        QT_QPA_PLATFORM=offscreen QTEST_FUNCTION_TIMEOUT=$qt_function_ms \
            ctest --test-dir build-tsan "${sel[@]}" -j"$jobs" --output-on-failure --timeout 900 ||
            status=1
        ;;
    *)
        echo "run-sanitizers: unknown stage '$stage' (asan, tsan or fuzz)" >&2
        exit 2
        ;;
    esac
    echo "run-sanitizers: $stage done in $(elapsed "$t0") s"
done
exit $status
