#!/usr/bin/env bash
# Build, run the robustness checks (the ASan/UBSan build's tests, a short fuzz of the
# scene loader, each in its own build folder), then every test of the main build with
# ctest, last, so its summary closes the output. Under CI=true a missing OpenCL device
# fails the kernel tests instead of skipping them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash ci/build.sh
# One PoCL kernel cache for the sanitizer run and the main ctest: the second finds the
# default device's kernels the first compiled.
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}"
bash ci/sanitize.sh
bash ci/fuzz.sh
# The program's own cache (built kernels, measured lanes) for the tests: the build's, not
# the user's.
export XDG_CACHE_HOME="${XDG_CACHE_HOME_FOR_TESTS:-$PWD/build/test-cache}"
# The CPU, and so the kernel code paths its tests cover (cmake/pocl_code_generation.cmake).
cpu_model=$(grep -m1 '^model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
if grep -m1 '^flags' /proc/cpuinfo | grep -qw avx512f; then
  echo "test: CPU $cpu_model, with AVX-512: PoCL's kernel tests take the AVX-512 path, then" \
       "the portable code (pocl_portable.*) and AVX2 code generation (pocl_avx2.*)"
else
  echo "test: CPU $cpu_model, no AVX-512: the kernels' AVX-512 path cannot run here and is" \
       "not tested; PoCL's kernel tests run the portable code, natively and for SSE2 (pocl_sse2.*)"
fi
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
