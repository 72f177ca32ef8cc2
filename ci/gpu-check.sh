#!/usr/bin/env bash
# What CI does here, on a machine with an NVIDIA GPU: register NVIDIA's OpenCL driver
# (libnvidia-opencl, installed with the driver) through an ICD folder of its own, run the
# kernel tests on it, then the benchmarks, and leave the results in OUT (default
# build/gpu-check), all in one run, so that a GPU machine held briefly is enough.
#   bash ci/gpu-check.sh            (after ci/build.sh, or it builds if cmake is there)
# Needs the ICD loader (libOpenCL.so.1) and the libraries build/raycaster links
# (libsimdjson14, libglfw3, libepoxy0: `ldd build/raycaster`). Where the machine lacks
# them, set CARRIED_DEBS to the carried .deb files (space-separated; OPENCL_LOADER_DEB
# names one more): they are unpacked, not installed.
# For a dry run elsewhere: GPU_CHECK_ICD_LIBRARY=libpocl.so.2 GPU_CHECK_KIND=CPU
# GPU_CHECK_QUICK=1 (one short repetition of each benchmark).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${OUT:-build/gpu-check}"
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The 64-bit library: ldconfig's, else the x86_64 folders first (a 32-bit copy under
# /usr/lib/i386-linux-gnu cannot be loaded).
find_nvidia() {
  ldconfig -p 2>/dev/null | awk '/libnvidia-opencl\.so\.1 .*x86-64/ {print $NF; exit}'
  find /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/local/nvidia /usr/lib \
    -name 'libnvidia-opencl.so.1*' -not -path '*i386*' 2>/dev/null | head -n 1
}
nvidia="${GPU_CHECK_ICD_LIBRARY:-$(find_nvidia | head -n 1 || true)}"
kind="${GPU_CHECK_KIND:-GPU}"
bench_runs=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=json)
[ -n "${GPU_CHECK_QUICK:-}" ] && bench_runs=(--benchmark_min_time=0.01 --benchmark_format=json)
if [ -z "$nvidia" ]; then
  echo "gpu-check: no libnvidia-opencl.so.1 on this machine (is the NVIDIA driver installed?)" >&2
  exit 1
fi
mkdir -p "$work/vendors"
echo "$nvidia" >"$work/vendors/nvidia.icd"
# Built first, without CI=true: an offline machine skips Intel's runtime download then.
[ -x build/raycaster ] || CI= bash ci/build.sh
export OCL_ICD_VENDORS="$work/vendors" CI=true XDG_CACHE_HOME="$work/cache"
read -r -a debs <<<"${CARRIED_DEBS:-} ${OPENCL_LOADER_DEB:-}"
if ((${#debs[@]})); then
  for deb in "${debs[@]}"; do dpkg -x "$deb" "$work/loader"; done
  export LD_LIBRARY_PATH="$work/loader/usr/lib/x86_64-linux-gnu${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
fi
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv >"$out/gpu.txt" 2>&1 || true
build/raycaster --list-devices | tee "$out/devices.txt"

status=0
for t in kernel_vs_reference_test hard_cases_test tile_kernel_test tile_kernel_scenes_test \
         incremental_frames_test program_cache_test launch_tuning_test; do
  if [ -x "build/tests/$t" ]; then
    "build/tests/$t" --gtest_brief=1 >"$out/$t.txt" 2>&1 || status=1
    tail -n 3 "$out/$t.txt"
  fi
done
build/raycaster --headless --tune --width 3840 --height 2160 --frames 30 \
  --output "$out/as4-4k.png" 2>&1 | tee "$out/tune.txt"
build/bench/implementations_bench "${bench_runs[@]}" >"$out/implementations.json"
build/bench/render_bench --benchmark_filter="^kernel/$kind" "${bench_runs[@]}" >"$out/render.json"
build/bench/many_spheres_bench --benchmark_filter='^ours/(field/(3|1000|10000)|sphereflake|clutter)/' \
  "${bench_runs[@]}" >"$out/many_spheres.json"
echo "gpu-check: results in $out (tests $( ((status == 0)) && echo passed || echo FAILED))"
exit "$status"
