#!/usr/bin/env bash
# Turns whitted_bench's JSON into docs/whitted_scaling.png (ms per frame against sphere
# count, log-log: shadows alone on the grid fields and mirrors with shadows on the
# clutter, ours and Embree's two ways, at 960x540). The tables of the same JSON (the
# Whitted scenes, the scaling points, the sphereflake's parts and the builds) come from
# docs/make_performance.py (kinds whitted and whitted_parts in docs/performance.md).
#   POCL_AFFINITY=1 build/bench/whitted_bench --benchmark_format=json \
#       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > docs/bench-whitted.json
#   bash docs/make_whitted_plot.sh docs/bench-whitted.json
# Needs python3 (standard library) and gnuplot (Debian: gnuplot-nox).
set -euo pipefail
json=${1:-docs/bench-whitted.json}
out=${2:-docs/whitted_scaling.png}
table=$(mktemp)
trap 'rm -f "$table"' EXIT

python3 - "$json" "$table" <<'PY'
import json, sys
rows = {}  # (scene, size) -> {side: result}
for r in json.load(open(sys.argv[1]))["benchmarks"]:
    if r.get("aggregate_name", "median") != "median" or r.get("error_occurred"):
        continue
    parts = r["run_name"].replace("/real_time", "").split("/")
    if len(parts) != 3:
        continue
    side, scene, size = parts
    rows.setdefault((scene, size), {})[side] = r
sides = ("ours", "embree_packets", "embree_single")
with open(sys.argv[2], "w") as out:
    for kind in ("shadows", "mirrors"):
        for side in sides:
            out.write(f'"{side}, {kind}"\n')
            points = sorted((by[side]["spheres"], by[side]["real_time"])
                            for (scene, _), by in rows.items()
                            if scene.startswith(f"scaling_{kind}_") and side in by)
            for spheres, ms in points:
                out.write(f"{spheres:.0f} {ms:.3f}\n")
            out.write("\n\n")
PY

gnuplot <<GP
set terminal pngcairo size 900,560 font ",10" noenhanced
set output "$out"
set title "Traced frame time against sphere count, 960x540 (2-core CPU, PoCL; medians)"
set xlabel "spheres (log scale)"
set ylabel "ms per frame (log scale)"
set logscale xy
set grid
set key outside right
plot for [i=0:5] "$table" index i using 1:2 with linespoints pt 7 title columnheader(1)
GP
echo "wrote $out" >&2
