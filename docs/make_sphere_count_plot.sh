#!/usr/bin/env bash
# Turns many_spheres_bench's JSON into docs/sphere_count.png (ms per frame against sphere
# count on the grid fields, log-log: tile lists, the all-spheres loop and Embree, at
# 1920x1080 and 3840x2160). The tables of the same JSON (every scene, the cost rule, the
# binning) come from docs/make_performance.py (kinds many_spheres, cost_rule and binning in
# docs/performance.md).
#   build/bench/many_spheres_bench --max_frame_seconds=10 --benchmark_format=json \
#       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > docs/many_spheres.json
#   bash docs/make_sphere_count_plot.sh docs/many_spheres.json
# Needs python3 (standard library) and gnuplot (Debian: gnuplot-nox).
set -euo pipefail
json=${1:-docs/many_spheres.json}
out=${2:-docs/sphere_count.png}
table=$(mktemp)
trap 'rm -f "$table"' EXIT

python3 - "$json" "$table" <<'PY'
import json, sys
rows = {}  # (scene, size) -> {renderer: (ms, counters)}
for r in json.load(open(sys.argv[1]))["benchmarks"]:
    if r.get("aggregate_name", "median") != "median" or r.get("error_occurred"):
        continue
    renderer, *scene, size = r["run_name"].replace("/real_time", "").split("/")
    rows.setdefault(("/".join(scene), size), {})[renderer] = r
# gnuplot blocks: one per renderer and size, "spheres ms" on the fields
with open(sys.argv[2], "w") as out:
    for renderer in ("ours", "ours_all_spheres", "embree"):
        for size in ("1920x1080", "3840x2160"):
            out.write(f'"{renderer} {size}"\n')
            for (scene, s), by in sorted(rows.items(), key=lambda kv: kv[1].get(renderer, {}).get("spheres", 0)):
                if s == size and scene.startswith("field/") and renderer in by:
                    out.write(f'{by[renderer]["spheres"]:.0f} {by[renderer]["real_time"]:.3f}\n')
            out.write("\n\n")
PY

gnuplot <<GP
set terminal pngcairo size 900,560 font ",10" noenhanced
set output "$out"
set title "Frame time against sphere count, grid fields (2-core CPU, PoCL; medians)"
set xlabel "spheres (log scale)"
set ylabel "ms per frame, kernel + read-back (log scale)"
set logscale xy
set grid
set key outside right
plot for [i=0:5] "$table" index i using 1:2 with linespoints pt 7 title columnheader(1)
GP
echo "wrote $out" >&2
