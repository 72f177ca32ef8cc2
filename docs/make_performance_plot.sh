#!/usr/bin/env bash
# Turns the benchmark's JSON into docs/speed_vs_error.png: Mrays/s against PSNR over the
# double reference, one line per variant through its three image sizes.
#   build/bench/render_bench --benchmark_format=json --benchmark_repetitions=5 \
#       --benchmark_report_aggregates_only=true > docs/bench.json
#   bash docs/make_performance_plot.sh docs/bench.json
# Needs python3 (standard library) and gnuplot (Debian: gnuplot-nox).
set -euo pipefail
json=${1:-docs/bench.json}
out=${2:-docs/speed_vs_error.png}
table=$(mktemp)
trap 'rm -f "$table"' EXIT

# One gnuplot data block per variant: "size Mrays/s PSNR". An image equal to the
# reference (PSNR infinite, 999 in the JSON) is drawn at 120 dB.
python3 - "$json" >"$table" <<'PY'
import json, sys
EXACT_DB = 120.0
series = {}
for r in json.load(open(sys.argv[1]))["benchmarks"]:
    if r.get("aggregate_name", "median") != "median" or "psnr_db" not in r:
        continue  # the drag frames carry no error against the reference
    parts = r["run_name"].replace("/real_time", "").split("/")
    variant = "/".join(parts[:-1]).replace("kernel/", "kernel ")
    series.setdefault(variant, []).append((parts[-1], r["Mrays_per_s"], min(r["psnr_db"], EXACT_DB)))
for variant, points in series.items():
    print(f'"{variant}"')
    for size, mrays, psnr in points:
        print(f'"{size}" {mrays:.2f} {psnr:.2f}')
    print("\n")
PY

blocks=$(grep -c '^"[a-z]' "$table" || true)
gnuplot <<GP
set terminal pngcairo size 900,560 font ",10" noenhanced
set output "$out"
set title "Speed against error, AS4 scene, this 2-core CPU (medians; 120 dB = identical to the reference)"
set xlabel "Mrays/s, frame = kernel + read-back (log scale)"
set ylabel "PSNR against the double reference, dB"
set logscale x
set xrange [10:1000]
set yrange [50:125]
set grid
set key outside right
plot for [i=0:$((blocks - 1))] "$table" index i using 2:3 with linespoints pt 7 title columnheader(1), \
     for [i=0:$((blocks - 1))] "$table" index i using 2:3:1 with labels offset char 0,0.8 font ",7" notitle
GP
echo "wrote $out"
