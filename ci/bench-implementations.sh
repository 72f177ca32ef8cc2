#!/usr/bin/env bash
# Runs bench/implementations_bench with every OpenCL implementation the build found
# (build/opencl-vendors/*: PoCL, rusticl on llvmpipe, Intel's CPU runtime) registered for
# this run only, writes docs/implementations.json and regenerates the tables of
# docs/performance.md from the JSONs (docs/make_performance.py; *OpenCL implementations*).
# Run after ci/build.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly vendors_all=build/opencl-vendors-all
rm -rf "$vendors_all"
mkdir -p "$vendors_all"
cp build/opencl-vendors/*/*.icd "$vendors_all/"
export OCL_ICD_VENDORS="$PWD/$vendors_all" RUSTICL_ENABLE=llvmpipe
build/bench/implementations_bench --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >docs/implementations.json
/usr/bin/python3 docs/make_performance.py docs/performance.md
