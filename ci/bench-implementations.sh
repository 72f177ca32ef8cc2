#!/usr/bin/env bash
# Runs bench/implementations_bench with every OpenCL implementation the build found
# (build/opencl-vendors/*: PoCL, rusticl on llvmpipe, Intel's CPU runtime) registered for
# this run only, and writes docs/implementations.json and the table in
# docs/implementations.md. Run after ci/build.sh; takes a few minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
readonly vendors_all=build/opencl-vendors-all
rm -rf "$vendors_all"
mkdir -p "$vendors_all"
cp build/opencl-vendors/*/*.icd "$vendors_all/"
export OCL_ICD_VENDORS="$PWD/$vendors_all" RUSTICL_ENABLE=llvmpipe
build/bench/implementations_bench --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >docs/implementations.json
/usr/bin/python3 docs/make_implementations_table.py docs/implementations.json >docs/implementations.md
cat docs/implementations.md
