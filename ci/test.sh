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
# The program's own cache (built kernels, measured lanes) for the tests: the build's, not
# the user's.
export XDG_CACHE_HOME="${XDG_CACHE_HOME_FOR_TESTS:-$PWD/build/test-cache}"
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
