#!/usr/bin/env bash
# Build, then run every test with ctest. Under CI=true a missing OpenCL device fails.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/build.sh
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
