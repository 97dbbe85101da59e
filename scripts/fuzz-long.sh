#!/bin/bash
# Runs the libFuzzer targets of tests/fuzz long, nice'd (nice -n 19) so that other work on the
# machine is not starved, JOBS targets at a time (default 1), and prints the execs of each.
#   scripts/fuzz-long.sh [SECONDS_PER_TARGET] [target...]   (default 3600 s, every target)
#   JOBS=2 scripts/fuzz-long.sh 3600                        (two targets at a time)
#   RUNS=10000000 scripts/fuzz-long.sh 86400 carmen         (stop at 10 M execs, or the time)
#   scripts/fuzz-long.sh smoke                              (CI's smoke: ctest -L fuzz, 30 s each)
# The targets are built in build-asan (the folder scripts/run-sanitizers.sh shares with the
# sanitized suite; only the fuzz targets and the engine are built here). Corpora grow in
# build-asan/tests/fuzz/corpus/<target> (kept between runs: a second run starts where the first
# stopped), findings land in build-asan/tests/fuzz/crashes/<target>/, logs beside them; the
# summary (execs, execs/s, exit status per target) is printed at the end and kept in
# build-asan/tests/fuzz/long-summary.txt. Exit code: 0 when every target ran clean.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
if [[ ${1:-} == smoke ]]; then
    exec bash scripts/run-sanitizers.sh fuzz
fi
seconds=${1:-3600}
shift || true
launcher=()
if command -v ccache >/dev/null; then
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
CC=clang CXX=clang++ cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DAUGMAP_BUILD_FUZZERS=ON \
    -DAUGMAP_BUILD_TESTS=ON -DAUGMAP_BUILD_APP=ON "${launcher[@]}" >/dev/null
nice -n 19 cmake --build build-asan -j"${BUILD_JOBS:-2}" --target fuzzers
out=build-asan/tests/fuzz
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
    mapfile -t targets < <(cut -d' ' -f1 "$out/targets.txt")
fi
summary=$out/long-summary.txt
: >"$summary"

# run_one <target>: one long run; appends its line to the summary.
run_one() {
    local t=$1 max_len seeds log rc=0 execs rate
    max_len=$(awk -v t="$t" '$1 == t { print $2 }' "$out/targets.txt")
    [[ -n $max_len ]] || { echo "fuzz_$t: no such target" | tee -a "$summary"; return 1; }
    seeds=tests/fuzz/corpus/$t
    [[ $t == scenario ]] && seeds=resources/scenarios
    [[ $t == edit_script ]] && seeds=resources/scenarios/edits
    mkdir -p "$out/corpus/$t" "$out/crashes/$t"
    log=$out/long-$t.log
    local extra=()
    [[ -n ${RUNS:-} ]] && extra=(-runs="$RUNS")
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        nice -n 19 "$out/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=600 -timeout=10 \
        -max_len="$max_len" -print_final_stats=1 -dict="tests/fuzz/dict/$t.dict" \
        -artifact_prefix="$out/crashes/$t/" "${extra[@]}" "$out/corpus/$t" "$seeds" \
        >"$log" 2>&1 || rc=$?
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    echo "fuzz_$t: $execs execs, $rate execs/s, exit $rc ($log)" >>"$summary"
    echo "fuzz_$t: $execs execs, $rate execs/s, exit $rc"
    return "$rc"
}

for t in "${targets[@]}"; do
    while [[ $(jobs -rp | wc -l) -ge ${JOBS:-1} ]]; do
        wait -n || true
    done
    run_one "$t" &
done
wait
echo "--- summary ($seconds s per target${RUNS:+, at most $RUNS runs}) ---"
sort "$summary"
! grep -q 'exit [1-9]\|no such target' "$summary"
