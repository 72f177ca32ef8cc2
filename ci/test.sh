#!/usr/bin/env bash
# Build, run the robustness checks (the ASan/UBSan build's tests, a short fuzz of the
# scene loader, each in its own build folder), then every test of the main build with
# ctest, last, so its summary closes the output. Under CI=true a missing OpenCL device
# fails the kernel tests instead of skipping them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/build.sh
bash ci/sanitize.sh
bash ci/fuzz.sh
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
