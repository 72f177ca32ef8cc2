#!/usr/bin/env bash
# Turns precision_bench's JSON (one file per implementation) into docs/speed_vs_error.png:
# one panel per scene, each precision mode's ms per frame against the share of pixels more
# than 2/255 off the double reference, both on log scales; an image within 2/255
# everywhere is drawn on the bottom line, "0".
#   OCL_ICD_VENDORS=build/opencl-vendors/pocl build/bench/precision_bench \
#       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
#       --benchmark_out=docs/precision_pocl.json --benchmark_out_format=json
#   (the same with build/opencl-vendors/rusticl and RUSTICL_ENABLE=llvmpipe)
#   bash docs/make_precision_plot.sh docs/precision_pocl.json docs/precision_rusticl.json
# Needs /usr/bin/python3 (standard library) and gnuplot (Debian: gnuplot-nox).
set -euo pipefail
pocl=${1:-docs/precision_pocl.json}
rusticl=${2:-docs/precision_rusticl.json}
out=${3:-docs/speed_vs_error.png}
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT

# One file per panel and implementation: "mode ms share", share floored at ZERO_LINE.
/usr/bin/python3 - "$data" "$pocl" "$rusticl" <<'PY'
import json, os, sys
ZERO_LINE = 1e-6
folder = sys.argv[1]
for label, path in (("pocl", sys.argv[2]), ("rusticl", sys.argv[3])):
    rows = {}
    for r in json.load(open(path))["benchmarks"]:
        if r.get("aggregate_name") != "median":
            continue
        _, scene, mode, size = r["run_name"].replace("/real_time", "").split("/")
        share = max(r["share_off_gt2"], ZERO_LINE)
        rows.setdefault(f"{scene}_{size}", []).append(f"{mode} {r['real_time']:.4f} {share:.3g}")
    for panel, lines in rows.items():
        with open(os.path.join(folder, f"{panel}.{label}"), "w") as f:
            f.write("\n".join(lines) + "\n")
PY

panels="as4_960x540 far_sphere_1e5_oblique_960x540 huge_sphere_eye_grazing_960x540
sphereflake_3_960x540 clutter_1000_960x540 clutter_1000_1920x1080"
{
    echo 'set terminal pngcairo size 1350,820 font ",9" noenhanced'
    echo "set output '$out'"
    echo 'set multiplot layout 2,3 title "Speed against error per scene, 2-core CPU (medians): PoCL (filled), rusticl on llvmpipe (open); 1e-06 = no pixel more than 2/255 off"'
    echo 'set logscale xy'
    echo 'set xlabel "ms per frame (kernel + read-back)"'
    echo 'set ylabel "share of pixels > 2/255 off"'
    echo 'set yrange [5e-7:1]'
    echo 'set key off'
    echo 'set grid'
    for panel in $panels; do
        echo "set title '${panel}'"
        plot="plot"
        for impl in pocl rusticl; do
            f="$data/$panel.$impl"
            [ -s "$f" ] || continue
            pt=7
            [ "$impl" = rusticl ] && pt=8
            plot+=" '$f' using 2:3 with points pt $pt ps 1.4 lc rgb '$([ "$impl" = pocl ] && echo '#1f5fbf' || echo '#c0392b')',"
            plot+=" '$f' using 2:3:1 with labels offset char 0,0.9 font ',8' tc rgb '#333333',"
        done
        echo "${plot%,}"
    done
    echo 'unset multiplot'
} >"$data/plot.gp"
gnuplot "$data/plot.gp"
echo "wrote $out"
