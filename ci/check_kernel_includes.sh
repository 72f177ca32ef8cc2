#!/bin/bash
# Every kernel file includes what it uses: each .cl file of kernels/, resolved on its own by
# cmake/embed_kernels.cmake (its includes and theirs, nothing else), must compile, in the
# build configurations that switch code on and off (lanes, fp64, the extended path, the
# traced kernels, an unrolled sphere loop). A syntax check by clang's OpenCL front end.
# Usage: ci/check_kernel_includes.sh [SOURCE_DIR [CLANG]]
set -euo pipefail
root=$(cd "${1:-$(dirname "$0")/..}" && pwd)
clang=${2:-$(command -v clang || true)}
if [ -z "$clang" ]; then
  echo "check_kernel_includes: no clang (ci/setup-debian.sh installs it)" >&2
  exit 1
fi
each=$(mktemp -d)
trap 'rm -rf "$each"' EXIT
cmake -DKERNEL_DIR="$root/kernels" -DEACH_DIR="$each" -P "$root/cmake/embed_kernels.cmake"

common="-DRC_FAST=0 -DRC_FMA=1 -DRC_MASK_REDUCTIONS=0 -DRC_DIRECTIONAL_COUNT=1
  -DRC_POINT_COUNT=1 -DRC_SPHERES_CONSTANT=1 -DRC_LIGHTS_CONSTANT=1 -DRC_TILE_WIDTH=16
  -DRC_TILE_HEIGHT=16 -DRC_HIGHLIGHT_FLOOR_LOG2=-126"
configurations=(
  "-DRC_LANES=16 -DRC_USE_DOUBLE=0 -DRC_EXTENDED=0"
  "-DRC_LANES=1 -DRC_USE_DOUBLE=0 -DRC_EXTENDED=1 -DRC_TRACE=1 -DRC_MAX_DEPTH=5 -DRC_BVH=1"
  "-DRC_LANES=4 -DRC_USE_DOUBLE=1 -DRC_EXTENDED=0 -DRC_TRACE=1 -DRC_SHADOWS=1 -DRC_MAX_DEPTH=0"
  "-DRC_LANES=16 -DRC_USE_DOUBLE=0 -DRC_EXTENDED=0 -DRC_TRACE=1 -DRC_SHADOWS=1 -DRC_MAX_DEPTH=3 -DRC_BVH=1"
  "-DRC_LANES=16 -DRC_USE_DOUBLE=0 -DRC_EXTENDED=2 -DRC_SPHERE_COUNT=3"
)
failed=0
for file in "$each"/*.cl; do
  for configuration in "${configurations[@]}"; do
    # shellcheck disable=SC2086 # the options are words
    errors=$("$clang" -x cl -cl-std=CL1.2 -Xclang -finclude-default-header -fsyntax-only \
      -Werror=implicit-function-declaration $common $configuration "$file" 2>&1 |
      grep -E "error:" || true)
    [ -z "$errors" ] && continue
    echo "check_kernel_includes: kernels/$(basename "$file") alone, with $configuration:" >&2
    echo "$errors" | head -5 >&2
    failed=1
    break
  done
done
[ "$failed" = 0 ] && echo "check_kernel_includes: every kernel file compiles from its own includes"
exit "$failed"
