#!/usr/bin/env bash
# Turns whitted_bench's JSON into docs/whitted_scaling.png (ms per frame against sphere
# count, log-log: shadows alone on the grid fields and mirrors with shadows on the
# clutter, ours and Embree's two ways, at 960x540) and prints the markdown table of the
# Whitted scenes: each traced frame against the same scene untraced and against Embree.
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
def rays(r):
    return f'{r["all_Mrays_per_s"]:.3g}'
print("| scene | size | spheres | ours (ms) | untraced (ms) | x untraced | Mrays/s | "
      "Embree packets (ms) | Embree single (ms) | best Embree / ours | Embree Mrays/s |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for (scene, size), by in sorted(rows.items(), key=lambda kv: (kv[0][1], kv[0][0])):
    o, u = by.get("ours"), by.get("ours_untraced")
    embree = [by[s] for s in ("embree_packets", "embree_single") if s in by]
    if not o or not u or not embree:
        continue
    best = min(embree, key=lambda r: r["real_time"])
    cell = lambda name: f'{by[name]["real_time"]:.3g}' if name in by else ""
    print(f'| {scene} | {size} | {o["spheres"]:.0f} | {o["real_time"]:.3g} | {u["real_time"]:.3g} | '
          f'{o["real_time"] / u["real_time"]:.1f} | {rays(o)} | {cell("embree_packets")} | '
          f'{cell("embree_single")} | {best["real_time"] / o["real_time"]:.2f} | {rays(best)} |')
print()
for (scene, size), by in sorted(rows.items()):
    if "ours_drag" in by and "ours" in by:
        d = by["ours_drag"]["real_time"]
        print(f'drag on {scene} at {size}: {d:.3g} ms a step, {d / by["ours"]["real_time"]:.2f} x its frame')
for r in json.load(open(sys.argv[1]))["benchmarks"]:
    if r["run_name"].split("/")[0] in ("bvh_build", "light_lists_build") and r.get("aggregate_name") == "median":
        print(f'{r["run_name"].replace("/real_time", "")}: {r["real_time"]:.3g} ms for {r["spheres"]:.0f} spheres')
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
