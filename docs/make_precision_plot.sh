#!/usr/bin/env bash
# Turns precision_bench's JSON (one file per implementation) into docs/speed_vs_error.png:
# one panel per scene, each precision mode's ms per frame against the share of pixels more
# than 2/255 off the double reference, both on log scales; an image within 2/255
# everywhere is drawn on the bottom line, "0".
#   OCL_ICD_VENDORS=build/opencl-vendors/pocl build/bench/precision_bench \
#       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
#       --benchmark_out=docs/precision_pocl.json --benchmark_out_format=json
#   (the same with build/opencl-vendors/rusticl and RUSTICL_ENABLE=llvmpipe)
#   bash docs/make_precision_plot.sh docs/precision_pocl.json docs/precision_rusticl.json \
#       docs/bench-raytrace.json
# The third file, raytrace_bench's JSON on PoCL (docs/performance.md, *Shadows and mirrors*),
# adds the traced scenes' panels: its scenes named <scene>, <scene>_fast and <scene>_double
# are the precise, fast and double modes. The tables of these JSONs come from
# docs/make_performance.py (kinds precision and trace in docs/performance.md).
# Needs /usr/bin/python3 (standard library) and gnuplot (Debian: gnuplot-nox).
set -euo pipefail
pocl=${1:-docs/precision_pocl.json}
rusticl=${2:-docs/precision_rusticl.json}
traced=${3:-docs/bench-raytrace.json}
out=${4:-docs/speed_vs_error.png}
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT

# One file per panel, implementation and mode: "ms share", share floored at ZERO_LINE.
/usr/bin/python3 - "$data" "$pocl" "$rusticl" "$traced" <<'PY'
import json, os, sys
ZERO_LINE = 1e-6
TRACED_SCENES = ("as4_mirrors", "hall_of_mirrors")
folder = sys.argv[1]

def write(scene, size, label, mode, r):
    share = max(r["share_off_gt2"], ZERO_LINE)
    with open(os.path.join(folder, f"{scene}_{size}.{label}.{mode}"), "w") as f:
        f.write(f"{r['real_time']:.4f} {share:.3g}\n")

def medians(path):
    return [r for r in json.load(open(path))["benchmarks"] if r.get("aggregate_name") == "median"]

for label, path in (("pocl", sys.argv[2]), ("rusticl", sys.argv[3])):
    for r in medians(path):
        _, scene, mode, size = r["run_name"].replace("/real_time", "").split("/")
        write(scene, size, label, mode, r)
for r in medians(sys.argv[4]):
    _, _, name, size = r["run_name"].replace("/real_time", "").split("/")
    for scene in TRACED_SCENES:
        for suffix, mode in (("", "precise"), ("_fast", "fast"), ("_double", "double")):
            if name == scene + suffix and "share_off_gt2" in r:
                write(scene, size, "pocl", mode, r)
PY

panels="as4_960x540 far_sphere_1e5_oblique_960x540 huge_sphere_eye_grazing_960x540
sphereflake_3_960x540 clutter_1000_960x540 clutter_1000_1920x1080
as4_mirrors_1920x1080 hall_of_mirrors_1920x1080"
modes="precise precise_ff float fast float_float double"
point_type() { # one shape per mode
    case $1 in precise) echo 7 ;; precise_ff) echo 5 ;; float) echo 9 ;; fast) echo 11 ;;
        float_float) echo 13 ;; double) echo 3 ;; esac
}
colour() { [ "$1" = pocl ] && echo '#1f5fbf' || echo '#c0392b'; }
{
    echo 'set terminal pngcairo size 1350,1290 font ",9" noenhanced'
    echo "set output '$out'"
    echo 'set multiplot layout 3,3 title "Speed against error per scene, 2-core CPU, medians. Blue: PoCL, red: rusticl on llvmpipe. 1e-06: no pixel more than 2/255 off. Last row: shadows and mirrors (PoCL)"'
    echo 'set logscale xy'
    echo 'set format y "%.0e"'
    echo 'set xlabel "ms per frame (kernel + read-back)"'
    echo 'set ylabel "share of pixels > 2/255 off"'
    echo 'set yrange [5e-7:2]'
    echo 'set grid'
    readonly key_panel=far_sphere_1e5_oblique_960x540 # it has every mode
    for panel in $panels; do
        echo "set title '${panel}'"
        first=0
        [ "$panel" = "$key_panel" ] && first=1
        if ((first)); then echo 'set key at graph 0.02,0.55 left maxrows 3 font ",8"'; else echo 'set key off'; fi
        plot="plot"
        for impl in pocl rusticl; do
            for mode in $modes; do
                f="$data/$panel.$impl.$mode"
                [ -s "$f" ] || continue
                title="notitle"
                ((first)) && [ "$impl" = pocl ] && title="title '$mode'"
                plot+=" '$f' using 1:2 with points pt $(point_type "$mode") ps 1.6 lc rgb '$(colour "$impl")' $title,"
            done
        done
        echo "${plot%,}"
    done
    echo 'unset multiplot'
} >"$data/plot.gp"
gnuplot "$data/plot.gp"
echo "wrote $out"
