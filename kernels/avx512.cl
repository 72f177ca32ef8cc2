/* AVX-512's own instructions for a few steps that lanes.cl and power.cl otherwise build
 * from portable operations. Used where the kernel compiler targets an x86 CPU with
 * AVX-512 and a work-item's lanes fill one 512-bit register: float kernels at 16 lanes on
 * PoCL, whose compiler defines __AVX512F__ for such a CPU and knows clang's x86
 * built-ins. Everywhere else (SPIR-V drivers such as rusticl, Oclgrind, GPUs, AVX2, fp64,
 * other lane counts) RC_AVX512 is 0 and the portable code runs; -DRC_AVX512=0, which the
 * host passes for RAYCASTER_AVX512=0 (host/opencl/kernel_path.h), asks for the portable
 * code on PoCL too (ci/oclgrind.sh compares it with Oclgrind's image bit for bit, which
 * the instructions below, as exact as the portable steps but not equal to them in the
 * last bit, would not be; the tests run both paths on a CPU with AVX-512). Each is one instruction:
 *   getexp, getmant: a float's exponent and its mantissa in [1, 2), denormals included;
 *   rint: round to nearest, ties to even (rndscale); scalef: x 2^n for integral n;
 *   rcp14, rsqrt14: 1/x and 1/sqrt(x) within 2^-14 relative, which one Newton step
 *   takes to float's rounding (the error squares, to 2^-28 and 1.5 2^-28).
 * Each replaces three to ten instructions: the bits of the exponent and mantissa moved
 * by hand, an integer estimate and two more Newton steps, a best-line estimate and two
 * more Newton steps. Together they shorten the AS4 frame (docs/performance.md, *CPUs and
 * kernel code paths*). */

#include "raycaster_types.h"

#if !defined(RC_AVX512) && !RC_USE_DOUBLE && RC_LANES == 16 && defined(__AVX512F__) &&        \
    defined(__has_builtin)
#if __has_builtin(__builtin_ia32_getexpps512_mask) &&                                         \
    __has_builtin(__builtin_ia32_getmantps512_mask) &&                                        \
    __has_builtin(__builtin_ia32_scalefps512_mask) &&                                         \
    __has_builtin(__builtin_ia32_rndscaleps_mask) &&                                          \
    __has_builtin(__builtin_ia32_rcp14ps512_mask) &&                                          \
    __has_builtin(__builtin_ia32_rsqrt14ps512_mask)
#define RC_AVX512 1
#endif
#endif
#ifndef RC_AVX512
#define RC_AVX512 0
#endif

#if RC_AVX512
/* The built-ins take GCC-style vectors; OpenCL's float16 is clang's ext_vector_type, of
 * the same size and layout, which __builtin_astype converts bit for bit. */
typedef float avx512_floats __attribute__((vector_size(64)));
#define RC_AVX512_ALL_LANES ((ushort)0xffff)
#define RC_AVX512_CURRENT_ROUNDING 4 /* _MM_FROUND_CUR_DIRECTION */
#define RC_AVX512_MANTISSA_1_2 0     /* getmant: [1, 2), the sign of the source */
#define RC_AVX512_ROUND_NEAREST 0    /* rndscale: no fraction bits kept, to nearest even */

#define RC_TO_AVX512(x) __builtin_astype((x), avx512_floats)
#define RC_FROM_AVX512(x) __builtin_astype((x), float16)

/* floor(log2 |x|) as a float: -inf for 0. */
float16 avx512_exponent(float16 x)
{
    return RC_FROM_AVX512(__builtin_ia32_getexpps512_mask(
        RC_TO_AVX512(x), RC_TO_AVX512(x), RC_AVX512_ALL_LANES, RC_AVX512_CURRENT_ROUNDING));
}

/* |x| / 2^floor(log2 |x|), in [1, 2). */
float16 avx512_mantissa(float16 x)
{
    return RC_FROM_AVX512(__builtin_ia32_getmantps512_mask(
        RC_TO_AVX512(x), RC_AVX512_MANTISSA_1_2, RC_TO_AVX512(x), RC_AVX512_ALL_LANES,
        RC_AVX512_CURRENT_ROUNDING));
}

/* x 2^n for integral n, as ldexp. */
float16 avx512_scale(float16 x, float16 n)
{
    return RC_FROM_AVX512(__builtin_ia32_scalefps512_mask(RC_TO_AVX512(x), RC_TO_AVX512(n),
                                                          RC_TO_AVX512(x), RC_AVX512_ALL_LANES,
                                                          RC_AVX512_CURRENT_ROUNDING));
}

float16 avx512_rint(float16 x)
{
    return RC_FROM_AVX512(__builtin_ia32_rndscaleps_mask(RC_TO_AVX512(x), RC_AVX512_ROUND_NEAREST,
                                                         RC_TO_AVX512(x), RC_AVX512_ALL_LANES,
                                                         RC_AVX512_CURRENT_ROUNDING));
}

/* 1/x within 2^-14 relative. */
float16 avx512_reciprocal_estimate(float16 x)
{
    return RC_FROM_AVX512(
        __builtin_ia32_rcp14ps512_mask(RC_TO_AVX512(x), RC_TO_AVX512(x), RC_AVX512_ALL_LANES));
}

/* 1/sqrt(x) within 2^-14 relative. */
float16 avx512_rsqrt_estimate(float16 x)
{
    return RC_FROM_AVX512(
        __builtin_ia32_rsqrt14ps512_mask(RC_TO_AVX512(x), RC_TO_AVX512(x), RC_AVX512_ALL_LANES));
}
#endif

#if RC_AVX512
/* Never run: a program holds it only where the compiler took this path, which the host
 * reads back from the program's kernel names (host/opencl/kernel_path.h). */
__kernel void rc_avx512_path(void) {}
#endif
