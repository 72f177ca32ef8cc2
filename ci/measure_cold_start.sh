#!/usr/bin/env bash
# Whole-process headless starts of AS4 and of the 10,000-sphere field (the cold-start
# target, docs/performance.md, *Start-up*: the field within 1.5x of AS4), alternating the two
# scenes, ROUNDS times each:
#   cold  every cache empty: a new POCL_CACHE_DIR and XDG_CACHE_HOME (the program cache and
#         the launch tuning) for each start
#   warm  both caches filled by an earlier start
# Prints each start, then the medians and their ratio per kind. POCL_AFFINITY=1 pins
# PoCL's threads, as the benchmarks do.
# Usage: ci/measure_cold_start.sh [RAYCASTER] [ROUNDS] [MAKE_SCENE]
set -euo pipefail
binary=$(realpath "${1:-build/raycaster}")
rounds=${2:-5}
make_scene=$(realpath "${3:-build/bench/make_scene}")
readonly FIELD_SPHERES=10000
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$make_scene" field "$FIELD_SPHERES" "$work/field.json" >/dev/null
export POCL_AFFINITY=1

# SCENE POCL_CACHE XDG_CACHE: the start's wall-clock seconds
start_seconds() {
    local args=()
    [[ $1 == field ]] && args=(--scene "$work/field.json")
    local t0 t1
    t0=$(date +%s.%N)
    POCL_CACHE_DIR=$2 XDG_CACHE_HOME=$3 "$binary" --headless "${args[@]}" -o "$work/out.bmp" \
        >/dev/null 2>"$work/log" || { cat "$work/log" >&2; return 1; }
    t1=$(date +%s.%N)
    echo "$t1 - $t0" | bc
}

for scene in as4 field; do # fill the warm caches
    start_seconds "$scene" "$work/warm-pocl" "$work/warm-xdg" >/dev/null
done
for ((i = 1; i <= rounds; ++i)); do
    for scene in as4 field; do
        echo "cold $scene $(start_seconds "$scene" "$work/cold-$i-$scene" "$work/cold-xdg-$i-$scene")"
        echo "warm $scene $(start_seconds "$scene" "$work/warm-pocl" "$work/warm-xdg")"
    done
done | tee "$work/times"
/usr/bin/python3 - "$work/times" <<'PY'
import statistics, sys
times = {}
for line in open(sys.argv[1]):
    kind, scene, seconds = line.split()
    times.setdefault((kind, scene), []).append(float(seconds))
for kind in ("cold", "warm"):
    as4 = statistics.median(times[(kind, "as4")])
    field = statistics.median(times[(kind, "field")])
    print(f"{kind}: AS4 {as4:.3f} s, field of 10,000 {field:.3f} s (medians), ratio {field / as4:.2f}")
PY
