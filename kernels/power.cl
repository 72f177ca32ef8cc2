/* max(x, 0)^k, the Phong highlight, for every lane at once.
 *
 * The built-in exp2/log2 are accurate but, on PoCL's CPU device, cost much of the frame
 * (docs/performance.md, *The AS4 frame*). In float mode this file computes exp2(k log2 x)
 * itself, branch-free and fully vectorised:
 *   log2 x: x = m 2^e with m in [sqrt(1/2), sqrt(2)), log2 m = (2/ln 2) atanh(s),
 *           s = (m - 1)/(m + 1), |s| <= 0.1716, atanh s = s + s^3/3 + ... + s^9/9
 *           (truncation below s^11/11 < 3.5e-10, under float's rounding);
 *   exp2 y: y = n + f, n = rint(y), |f| <= 1/2, 2^f = e^(f ln 2) by its Taylor series to
 *           the 7th power (truncation below 6e-9), 2^n assembled in the exponent bits.
 *           rint is y + 1.5 2^23 rounded to float, less 1.5 2^23: exact for |y| < 2^22,
 *           ties to even like rint, and n's bits are then the sum's low mantissa bits.
 *           PoCL's own rint is about ten vector instructions on AVX-512.
 * Both stay within a few float ulps, so the highlight keeps float's accuracy even at
 * ksp = 1e4 (k log2 x is what matters, and its relative error stays ~1e-7).
 * With AVX-512 (kernels/avx512.cl) the exponent and mantissa come from getexp and
 * getmant, 1/d from rcp14 and one Newton step, rint from rndscale and 2^n from scalef:
 * the same steps in fewer instructions.
 * Fast mode uses them too (PoCL's native_exp2/native_log2 are no faster than the
 * built-ins); fp64 mode uses the built-ins. */

#include "lanes.cl"

#if !RC_USE_DOUBLE

#define RC_INV_LN2_TIMES_2 2.8853900817779268f /* 2 / ln 2 */
#define RC_LN2 0.69314718055994531f
#define RC_SQRT_HALF 0.70710678118654752f
#define RC_FLOAT_MIN_NORMAL 1.17549435e-38f
#define RC_DENORMAL_SCALE 16777216.0f /* 2^24 lifts a denormal into the normal range */
#define RC_DENORMAL_SCALE_LOG2 24
#define RC_EXPONENT_BIAS 127
#define RC_MANTISSA_BITS 23
#define RC_MANTISSA_MASK 0x007fffff
#define RC_EXP2_MIN (-126.0f) /* below: the result is under float's smallest normal */
#define RC_EXP2_MAX 127.0f
#define RC_ROUNDING_SHIFTER 12582912.0f /* 1.5 2^23: float's spacing there is 1 */

#define as_vmask RC_CAT(as_, RC_VTYPE(int))
#define as_vreal RC_CAT(as_, RC_VTYPE(float))
#define as_vuint RC_CAT(as_, RC_VTYPE(uint))
#define to_vreal_from_mask RC_CAT(convert_, RC_VTYPE(float))

/* 1/d for d in [1 + sqrt(1/2), 1 + sqrt(2)] without a division (the slowest vector
 * instruction there is): the best line A - B d for 1/d on the interval in relative error
 * (equioscillating: A = B (lo + hi), B = 2 / (mid^2 + lo hi)), at most 1.5% off, then
 * three Newton steps y (2 - d y), each squaring the error (2.2e-4, 5e-8, then float's
 * rounding). */
#define RC_RECIPROCAL_LINE_A 0.98506150f
#define RC_RECIPROCAL_LINE_B 0.23901600f

vreal reciprocal_newton_step(vreal y, vreal d)
{
    return y * (2.0f - d * y);
}

vreal reciprocal_near_2(vreal d)
{
#if RC_AVX512
    return reciprocal_newton_step(avx512_reciprocal_estimate(d), d);
#else
    const vreal y = RC_RECIPROCAL_LINE_A - RC_RECIPROCAL_LINE_B * d;
    return reciprocal_newton_step(reciprocal_newton_step(reciprocal_newton_step(y, d), d), d);
#endif
}

/* x > 0 as m 2^e, m in [1, 2), e a float. */
typedef struct {
    vreal mantissa;
    vreal exponent;
} float_parts;

float_parts parts_of(vreal x)
{
    float_parts p;
#if RC_AVX512
    p.mantissa = avx512_mantissa(x);
    p.exponent = avx512_exponent(x);
#else
    const vmask denormal = x < (vreal)(RC_FLOAT_MIN_NORMAL);
    const vreal scaled = select(x, x * RC_DENORMAL_SCALE, denormal);
    const vmask bits = as_vmask(scaled);
    p.mantissa = as_vreal((bits & RC_MANTISSA_MASK) | (RC_EXPONENT_BIAS << RC_MANTISSA_BITS));
    p.exponent = to_vreal_from_mask((bits >> RC_MANTISSA_BITS) - RC_EXPONENT_BIAS -
                                    select((vmask)(0), (vmask)(RC_DENORMAL_SCALE_LOG2), denormal));
#endif
    return p;
}

/* log2 of x > 0; -inf for x == 0. */
vreal poly_log2(vreal x)
{
    const float_parts p = parts_of(x);
    /* the mantissa folded into [sqrt(1/2), sqrt(2)) */
    const vmask high = p.mantissa > (vreal)(1.0f / RC_SQRT_HALF);
    const vreal m = select(p.mantissa, p.mantissa * 0.5f, high);
    const vreal e = select(p.exponent, p.exponent + 1.0f, high);

    const vreal s = (m - 1.0f) * reciprocal_near_2(m + 1.0f);
    const vreal s2 = s * s;
    const vreal series =
        s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9)))));
    const vreal result = e + RC_INV_LN2_TIMES_2 * series;
    return select(result, (vreal)(-INFINITY), x == (vreal)(0));
}

/* 2^y; 0 below 2^-126. */
vreal poly_exp2(vreal y)
{
    const vreal clamped = clamp(y, (vreal)(RC_EXP2_MIN), (vreal)(RC_EXP2_MAX));
#if RC_AVX512
    const vreal n = avx512_rint(clamped);
#else
    const vreal shifted = clamped + RC_ROUNDING_SHIFTER;
    const vreal n = shifted - RC_ROUNDING_SHIFTER; /* rint(clamped) */
#endif
    const vreal z = (clamped - n) * RC_LN2;
    const vreal series =
        1.0f +
        z * (1.0f +
             z * (1.0f / 2 +
                  z * (1.0f / 6 +
                       z * (1.0f / 24 + z * (1.0f / 120 + z * (1.0f / 720 + z * (1.0f / 5040)))))));
#if RC_AVX512
    const vreal scaled = avx512_scale(series, n);
#else
    /* the shifter's own bits are shifted out, leaving n + bias (in [1, 254]); unsigned, as
     * a signed shift past the top bit is undefined */
    const vreal scaled = series * as_vreal((as_vuint(shifted) + (uint)RC_EXPONENT_BIAS)
                                           << (uint)RC_MANTISSA_BITS);
#endif
    return select(scaled, (vreal)(0), y < (vreal)(RC_EXP2_MIN));
}

#define RC_POW_EXP2 poly_exp2
#define RC_POW_LOG2 poly_log2
#else
#define RC_POW_EXP2 exp2
#define RC_POW_LOG2 log2
#endif

/* The highlight is dropped where k log2 x < RC_HIGHLIGHT_FLOOR_LOG2, a build constant the
 * host chooses per scene (host/render/highlight_floor.h) so that what is dropped, ks S I
 * x^k, is under 2^-24 in every channel: a sixty-five-thousandth of an 8-bit step. It lets
 * a uniform branch skip the log and the exponential wherever a steep highlight is out of
 * reach (specular_power). The branch, the full computation and a drag's re-shade apply
 * the same test to the same k log2 x, so they agree in every lane. */
/* The branch's bound is k (x - 1) / ln 2 >= k log2 x (ln x <= x - 1). It skips one below
 * the floor: a margin of 1/|floor| (4% at -24) for the rounding of both, a few float ulps
 * each, so that wherever it skips, k log2 x as power_from_log2 computes it is below the
 * floor too. */
#define RC_HIGHLIGHT_SKIP_LOG2 (RC_HIGHLIGHT_FLOOR_LOG2 - 1)
#define RC_INV_LN2 1.4426950408889634f

/* 2^(k log2_x) with 0^0 = 1 (OpenCL's powr(0,0) is NaN; docs/spec.md, "Shading", wants
 * pow's 1), and 0 below the floor. log2(0) = -inf gives 0 for k > 0. */
vreal power_from_log2(vreal log2_x, vreal k)
{
    const vmask k_zero = (vmask)(k == (vreal)(0));
    const vreal y = k * log2_x;
    const vmask below_floor = (vmask)(y < (vreal)(RC_HIGHLIGHT_FLOOR_LOG2));
    return select(select(RC_POW_EXP2(y), (vreal)(0), below_floor), (vreal)(1), k_zero);
}

/* max(x, 0)^k, as power_from_log2. Inlined into a traced path's shading (kernels/trace.cl),
 * where it takes fewer instructions; a call in the plain frame's, whose speed was measured
 * with it so (docs/experiments.md). */
RC_ALWAYS_INLINE vreal specular_power_inline(vreal cos_angle, vreal k)
{
    const vreal x = fmax(cos_angle, (vreal)(0));
    const vmask k_zero = (vmask)(k == (vreal)(0));
    /* Where no lane faces the reflection (x = 0) or can reach the floor, and none has
     * k = 0, every lane's power is exactly 0: a uniform branch skips the log and the
     * exponential, which most of a sphere's pixels need for at least one of the lights.
     * With ksp 150 and AS4's floor of -24 the bound skips wherever x < 0.88. */
    const vreal bound = k * (x - (real_t)1) * (real_t)RC_INV_LN2;
    const vmask needed = (vmask)(x > (vreal)(0)) &
                         (vmask)(bound >= (vreal)(RC_HIGHLIGHT_SKIP_LOG2));
    if (!RC_ANY(needed | k_zero))
        return (vreal)(0);
    return power_from_log2(RC_POW_LOG2(x), k);
}

vreal specular_power(vreal cos_angle, vreal k)
{
    return specular_power_inline(cos_angle, k);
}

/* log2 max(x, 0), -inf where x <= 0: what a drag keeps of a highlight, since k changes.
 * power_from_log2 of it is specular_power(x, k) in every lane: where x <= 0 that is
 * 2^-inf = 0 for k > 0 and 1 for k = 0, and below the floor 0, what specular_power's
 * uniform branch returns. */
vreal highlight_log2(vreal cos_angle)
{
    return RC_POW_LOG2(fmax(cos_angle, (vreal)(0)));
}
