#!/bin/sh
# Reproduces EXPERIMENTS.md: every lab scenario mapped headless with the default RBPF (30
# particles, seed 1), once without and once with its edit script
# (resources/scenarios/edits/<scenario>.json), REPEAT times each, interleaved; copies the
# pictures of the first pair here and prints the table. One mapper thread, so that CPU time
# measures the work (the maps do not depend on the thread count).
#   docs/experiments/run.sh [BUILD_DIR] [REPEAT]     (BUILD_DIR holds app/augmap-cli)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
repeat=${2:-3}
cli=$build/app/augmap-cli
out=${AUGMAP_EXPERIMENTS_OUT:-/tmp/augmap-experiments}
scenarios="lab lab-low-high lab-clutter lab-slip lab-glass-skew"
mkdir -p "$out"
for s in $scenarios; do
    for k in $(seq 1 "$repeat"); do
        "$cli" run --scenario "$s" --threads 1 --out "$out/$s-robot-$k" --quiet 2>/dev/null
        "$cli" run --scenario "$s" --threads 1 --edits "$root/resources/scenarios/edits/$s.json" \
            --out "$out/$s-edited-$k" --quiet 2>/dev/null
    done
    cp "$out/$s-robot-1/robot.png" "$here/$s-robot.png"
    cp "$out/$s-edited-1/edited.png" "$here/$s-edited.png"
done
# Pose correction with the odometry-only mapper, which cannot recover from the slip itself.
# Its runs are short (0.4 s), so they are repeated 3 times as often.
for k in $(seq 1 $((3 * repeat))); do
    "$cli" run --scenario lab-slip --mapper odometry --out "$out/lab-slip-odometry-robot-$k" --quiet 2>/dev/null
    "$cli" run --scenario lab-slip --mapper odometry --edits "$root/resources/scenarios/edits/lab-slip.json" \
        --out "$out/lab-slip-odometry-edited-$k" --quiet 2>/dev/null
done
cp "$out/lab-slip-odometry-robot-1/robot.png" "$here/lab-slip-odometry-robot.png"
cp "$out/lab-slip-odometry-edited-1/edited.png" "$here/lab-slip-odometry-edited.png"
python3 - "$out" "$repeat" $scenarios <<'PY'
import json, statistics, sys
out, repeat, scenarios = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
def m(path): return json.load(open(path + "/metrics.json"))
print("| scenario | F1 robot only | F1 before edits | F1 after edits | F1 end | actions | "
      "tile clicks | mapping CPU s without / with edits | overhead | mapping wall s without / with edits |")
print("|---|---|---|---|---|---|---|---|---|---|")
rows = [(s, [f"{out}/{s}-robot-{k}" for k in range(1, repeat + 1)],
         [f"{out}/{s}-edited-{k}" for k in range(1, repeat + 1)]) for s in scenarios]
rows.append(("lab-slip (odometry mapper)",
             [f"{out}/lab-slip-odometry-robot-{k}" for k in range(1, 3 * repeat + 1)],
             [f"{out}/lab-slip-odometry-edited-{k}" for k in range(1, 3 * repeat + 1)]))
for name, plain, edited in rows:
    r, e = m(plain[0]), m(edited[0])
    a = e["accuracy"]
    med = lambda runs, key: statistics.median(m(p)[key] for p in runs)
    c0, c1 = med(plain, "mapping_cpu_seconds"), med(edited, "mapping_cpu_seconds")
    w0, w1 = med(plain, "mapping_wall_seconds"), med(edited, "mapping_wall_seconds")
    print(f"| {name} | {r['accuracy']['end']['f1']:.4f} | {a['before_edits']['f1']:.4f} | "
          f"{a['after_edits']['f1']:.4f} | {a['end']['f1']:.4f} | {e['actions']} | "
          f"{e['tile_clicks_equivalent']} | {c0:.2f} / {c1:.2f} | {100 * (c1 - c0) / c0:+.1f} % | "
          f"{w0:.2f} / {w1:.2f} |")
PY
