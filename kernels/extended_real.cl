/* Extended precision for the few spheres that float cannot render (host/render/
 * conditioning.cpp flags them, per sphere): a float kernel built with RC_EXTENDED takes
 * those spheres' ray/sphere steps in `xreal`, one value per lane, and everything else in
 * float. RC_EXTENDED is
 *   RC_EXTENDED_FLOAT_FLOAT: xreal is an unevaluated sum hi + lo of two floats, about 48
 *     significant bits, from the error-free transformations (Dekker, Knuth; the
 *     arithmetic of Hida, Li and Bailey's double-double library, with floats): two-sum,
 *     and two-product by fma, or Dekker's split where the device has no fused
 *     multiply-add (RC_FMA 0). Float's range, every device.
 *   RC_EXTENDED_FP64: xreal is a double, where the device has fp64 and it is faster.
 * Both give the same functions, so kernels/extended_intersection.cl is written once.
 * Error-free transformations need each operation rounded as written: the kernels are
 * never built with -cl-fast-relaxed-math, and no sum below that recovers a rounding error
 * holds a product, so contraction into fma (FP_CONTRACT, on by default) cannot touch
 * them; where it fuses a product and a sum here, the result is only more accurate. */

#include "lanes.cl"
#if RC_EXTENDED && (RC_USE_DOUBLE || RC_FAST)
#error "RC_EXTENDED is for the precise float kernels"
#endif
#if RC_EXTENDED

#if RC_EXTENDED == RC_EXTENDED_FP64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable

typedef RC_VTYPE(double) xreal;
#define to_xreal RC_CAT(convert_, RC_VTYPE(double))
#define to_xmask RC_CAT(convert_, RC_VTYPE(long))
#define xr_to_vmask RC_CAT(convert_, RC_VTYPE(int))

/* hi + lo, rounded once: what the host split */
xreal xr_parts(float hi, float lo)
{
    return (xreal)((double)hi + (double)lo);
}
xreal xr_lanes(vreal a)
{
    return to_xreal(a);
}
vreal xr_round(xreal a)
{
    return to_vreal(a);
}
xreal xr_add(xreal a, xreal b)
{
    return a + b;
}
xreal xr_sub(xreal a, xreal b)
{
    return a - b;
}
xreal xr_neg(xreal a)
{
    return -a;
}
xreal xr_mul(xreal a, xreal b)
{
    return a * b;
}
xreal xr_div(xreal a, xreal b)
{
    return a / b;
}
xreal xr_sqrt(xreal a)
{
    return sqrt(fmax(a, (xreal)(0)));
}
vmask xr_less(xreal a, xreal b)
{
    return xr_to_vmask(a < b);
}
vmask xr_sign_negative(xreal a)
{
    return xr_to_vmask(signbit(a));
}
vmask xr_at_least_zero(xreal a)
{
    return xr_to_vmask(a >= (xreal)(0));
}
xreal xr_select(xreal keep, xreal take, vmask where)
{
    return select(keep, take, to_xmask(where));
}

#else /* RC_EXTENDED_FLOAT_FLOAT */

typedef struct {
    vreal hi, lo; /* |lo| <= half an ulp of hi */
} xreal;

xreal xr_make(vreal hi, vreal lo)
{
    xreal r = {hi, lo};
    return r;
}

/* a + b exactly, as the rounded sum and its error (Knuth; no condition on a and b) */
xreal two_sum(vreal a, vreal b)
{
    const vreal s = a + b;
    const vreal b_part = s - a;
    const vreal a_part = s - b_part;
    return xr_make(s, (a - a_part) + (b - b_part));
}

/* a + b exactly, where |a| >= |b| or a == 0 (Dekker) */
xreal fast_two_sum(vreal a, vreal b)
{
    const vreal s = a + b;
    return xr_make(s, b - (s - a));
}

#if RC_FMA
/* a * b exactly: the fused multiply-add returns the product's rounding error */
xreal two_product(vreal a, vreal b)
{
    const vreal p = a * b;
    return xr_make(p, fma(a, b, -p));
}
#else
/* Where the device has no fused multiply-add (RC_FMA 0: rusticl and Intel's CPU runtime
 * report none, and fma() is then emulated in software, at a far longer build:
 * docs/experiments.md), Dekker's product: Veltkamp's split a = hi + lo into 12-bit halves,
 * whose products are exact. */
#define RC_SPLIT_FACTOR 4097.0f /* 2^12 + 1 */

xreal split_float(vreal a)
{
    const vreal scaled = RC_SPLIT_FACTOR * a;
    const vreal excess = scaled - a;
    const vreal hi = scaled - excess;
    return xr_make(hi, a - hi);
}

xreal two_product(vreal a, vreal b)
{
    const vreal p = a * b;
    const xreal as = split_float(a);
    const xreal bs = split_float(b);
    const vreal error = ((as.hi * bs.hi - p) + as.hi * bs.lo + as.lo * bs.hi) + as.lo * bs.lo;
    return xr_make(p, error);
}
#endif

xreal xr_parts(float hi, float lo)
{
    return xr_make((vreal)(hi), (vreal)(lo));
}
xreal xr_lanes(vreal a)
{
    return xr_make(a, (vreal)(0));
}
vreal xr_round(xreal a)
{
    return a.hi + a.lo;
}

/* The accurate sum (Hida, Li and Bailey's ieee_add): both parts added error-free, so a
 * cancellation of the high parts (the discriminant r^2 - |l|^2, the clearance
 * |e - c|^2 - r^2) keeps the low parts' bits. */
xreal xr_add(xreal a, xreal b)
{
    const xreal s = two_sum(a.hi, b.hi);
    const xreal t = two_sum(a.lo, b.lo);
    const xreal u = fast_two_sum(s.hi, s.lo + t.hi);
    return fast_two_sum(u.hi, u.lo + t.lo);
}
xreal xr_neg(xreal a)
{
    return xr_make(-a.hi, -a.lo);
}
xreal xr_sub(xreal a, xreal b)
{
    return xr_add(a, xr_neg(b));
}

xreal xr_mul(xreal a, xreal b)
{
    const xreal p = two_product(a.hi, b.hi);
    return fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

/* a * b for a float b */
xreal xr_mul_float(xreal a, vreal b)
{
    const xreal p = two_product(a.hi, b);
    return fast_two_sum(p.hi, p.lo + a.lo * b);
}

/* Long division: a first quotient from the high parts, then the quotient of what is left
 * (computed exactly enough by the products above) corrects it. */
xreal xr_div(xreal a, xreal b)
{
    const vreal q1 = a.hi / b.hi;
    const xreal rest = xr_sub(a, xr_mul_float(b, q1));
    const vreal q2 = rest.hi / b.hi;
    return fast_two_sum(q1, q2);
}

/* One Newton step from float's root x: sqrt(a) = x + (a - x^2) / (2x); a - x^2 is formed
 * exactly from x^2's two-product. Zero (and anything not above it) gives zero. */
xreal xr_sqrt(xreal a)
{
    const vreal x = sqrt(fmax(a.hi, (vreal)(0)));
    const xreal square = two_product(x, x);
    const vreal rest = ((a.hi - square.hi) - square.lo) + a.lo;
    const vmask positive = x > (vreal)(0);
    const vreal correction = select((vreal)(0), rest / ((real_t)2 * x), positive);
    return fast_two_sum(x, correction);
}

/* Comparisons of normalised pairs: the high parts decide unless they are equal. */
vmask xr_less(xreal a, xreal b)
{
    return (a.hi < b.hi) | ((a.hi == b.hi) & (a.lo < b.lo));
}
vmask xr_sign_negative(xreal a)
{
    return (a.hi < (real_t)0) | ((a.hi == (real_t)0) & (a.lo < (real_t)0));
}
vmask xr_at_least_zero(xreal a)
{
    return (a.hi > (real_t)0) | ((a.hi == (real_t)0) & (a.lo >= (real_t)0));
}
xreal xr_select(xreal keep, xreal take, vmask where)
{
    return xr_make(select(keep.hi, take.hi, where), select(keep.lo, take.lo, where));
}

#endif

/* 3-vectors of xreal, one per lane. */
typedef struct {
    xreal x, y, z;
} xvec3;

xvec3 xvec3_parts(uvec3 hi, uvec3 lo)
{
    xvec3 r = {xr_parts(hi.x, lo.x), xr_parts(hi.y, lo.y), xr_parts(hi.z, lo.z)};
    return r;
}
xvec3 xvec3_lanes(lvec3 a)
{
    xvec3 r = {xr_lanes(a.x), xr_lanes(a.y), xr_lanes(a.z)};
    return r;
}
xvec3 xvec3_add(xvec3 a, xvec3 b)
{
    xvec3 r = {xr_add(a.x, b.x), xr_add(a.y, b.y), xr_add(a.z, b.z)};
    return r;
}
xvec3 xvec3_sub(xvec3 a, xvec3 b)
{
    xvec3 r = {xr_sub(a.x, b.x), xr_sub(a.y, b.y), xr_sub(a.z, b.z)};
    return r;
}
xvec3 xvec3_scale(xvec3 a, xreal s)
{
    xvec3 r = {xr_mul(a.x, s), xr_mul(a.y, s), xr_mul(a.z, s)};
    return r;
}
/* a + s * b */
xvec3 xvec3_madd(xvec3 a, xreal s, xvec3 b)
{
    return xvec3_add(a, xvec3_scale(b, s));
}
xreal xvec3_dot(xvec3 a, xvec3 b)
{
    return xr_add(xr_add(xr_mul(a.x, b.x), xr_mul(a.y, b.y)), xr_mul(a.z, b.z));
}
lvec3 xvec3_round(xvec3 a)
{
    lvec3 r = {xr_round(a.x), xr_round(a.y), xr_round(a.z)};
    return r;
}

#endif
