#!/usr/bin/env bash
# The AVX-512 kernel path (kernels/avx512.cl) compiled, not run, for an AVX-512 CPU on any
# x86-64 machine: clang builds the embedded kernel source as PoCL would for
# skylake-avx512 (16 float lanes), and the assembly must define rc_avx512_path and use each
# of avx512.cl's instructions; built with -DRC_AVX512=0 (RAYCASTER_AVX512=0) it must use
# none of them. Only a CPU with AVX-512 can run that code (the pocl_portable tests there);
# this keeps it building everywhere else.
# Usage: ci/avx512_compile_check.sh CLANG GENERATED_KERNEL_SOURCE_CPP
set -euo pipefail
clang=$1
generated=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$generated" "$work/kernels.cl" <<'PY'
import sys
text = open(sys.argv[1]).read()
start = text.index('R"rc_kernel_source(') + len('R"rc_kernel_source(')
open(sys.argv[2], "w").write(text[start:text.index(')rc_kernel_source"')])
PY
options=(-DRC_LANES=16 -DRC_USE_DOUBLE=0 -DRC_FAST=0 -DRC_EXTENDED=0 -DRC_FMA=1
         -DRC_MASK_REDUCTIONS=1 -DRC_DIRECTIONAL_COUNT=1 -DRC_POINT_COUNT=1
         -DRC_SPHERES_CONSTANT=1 -DRC_LIGHTS_CONSTANT=1 -DRC_TILE_WIDTH=16 -DRC_TILE_HEIGHT=16
         -DRC_HIGHLIGHT_FLOOR_LOG2=-24)
readonly instructions=(vgetexpps vgetmantps vscalefps vrndscaleps vrcp14ps vrsqrt14ps)
compile() { # extra options; the assembly on stdout
    "$clang" -x cl -cl-std=CL1.2 -Xclang -finclude-default-header \
        --target=x86_64-unknown-linux-gnu -march=skylake-avx512 -O2 "${options[@]}" "$@" \
        -S -o - "$work/kernels.cl"
}
compile >"$work/avx512.s"
compile -DRC_AVX512=0 >"$work/portable.s"
status=0
grep -q '^rc_avx512_path:' "$work/avx512.s" ||
    { echo "avx512: FAIL: no rc_avx512_path in the AVX-512 build" >&2; status=1; }
! grep -q '^rc_avx512_path:' "$work/portable.s" ||
    { echo "avx512: FAIL: rc_avx512_path in the portable build" >&2; status=1; }
for instruction in "${instructions[@]}"; do
    grep -q "$instruction" "$work/avx512.s" ||
        { echo "avx512: FAIL: the AVX-512 build does not use $instruction" >&2; status=1; }
    ! grep -q "$instruction" "$work/portable.s" ||
        { echo "avx512: FAIL: the portable build uses $instruction" >&2; status=1; }
done
((status == 0)) && echo "avx512: the AVX-512 path compiles for skylake-avx512 and uses" \
    "${instructions[*]}; the portable build uses none of them"
exit $status
