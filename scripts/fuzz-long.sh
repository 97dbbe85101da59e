#!/bin/bash
# Builds the libFuzzer targets (clang, build-fuzz) and runs each long, one at a time, nice'd,
# so that other work on the machine is not starved. Usage:
#   scripts/fuzz-long.sh [SECONDS_PER_TARGET] [target...]     (default 3600 s, every target)
#   scripts/fuzz-long.sh smoke                                 (the ctest -L fuzz smoke run)
# Logs and the growing corpora stay in build-fuzz/tests/fuzz; a summary of execs per target is
# printed at the end (and kept in build-fuzz/tests/fuzz/long-summary.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
launcher=()
if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DAUGMAP_BUILD_FUZZERS=ON -DAUGMAP_BUILD_APP=OFF -DAUGMAP_BUILD_TESTS=OFF \
    "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"${JOBS:-2}"
if [[ ${1:-} == smoke ]]; then
    exec ctest --test-dir build-fuzz -L fuzz -j"${JOBS:-2}" --output-on-failure
fi
seconds=${1:-3600}
shift || true
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] ||
    targets=(carmen map_yaml grid_json session journal edit_script scenario)
out=build-fuzz/tests/fuzz
summary=$out/long-summary.txt
: >"$summary"
for t in "${targets[@]}"; do
    seeds=tests/fuzz/corpus/$t
    [[ $t == scenario ]] && seeds=resources/scenarios
    [[ $t == edit_script ]] && seeds=resources/scenarios/edits
    mkdir -p "$out/corpus/$t" "$out/crashes/$t"
    log=$out/long-$t.log
    rc=0
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        nice -n 19 "$out/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=600 -timeout=10 \
        -max_len=65536 -print_final_stats=1 -dict="tests/fuzz/dict/$t.dict" \
        -artifact_prefix="$out/crashes/$t/" "$out/corpus/$t" "$seeds" >"$log" 2>&1 || rc=$?
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz_$t: $execs execs in $seconds s, exit $rc ($log)" | tee -a "$summary"
done
