/* Lane types: each work-item shades RC_LANES neighbouring pixels of one row at once,
 * so the arithmetic below is explicit SIMD that PoCL maps straight onto vector
 * registers (its implicit work-item vectoriser gives up on this kernel's control flow).
 * With RC_LANES == 1 the same code is plain scalar code, which is what GPUs want.
 *
 * Build-time constants (from the host, -D): RC_LANES in {1,2,4,8,16}; RC_USE_DOUBLE 0|1;
 * RC_FAST 0|1 (the textbook roots and fewer Newton steps; no -cl-fast-relaxed-math,
 * so every compiler keeps the written order of operations); RC_MASK_REDUCTIONS 0|1
 * (lanes_any below).
 */

#include "avx512.cl"
/* Workaround (clang 15, PoCL 3.1, on a CPU without AVX-512): every function taking or
 * returning a 16-lane vector draws "AVX vector argument ... without 'avx512f' enabled
 * changes the ABI" (-Wpsabi), one each on a cold build's stderr. The ABI is the
 * kernel's own, all of it in one module and inlined, so no caller on another ABI exists. */
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wunknown-warning-option"
#pragma clang diagnostic ignored "-Wpsabi"
#endif

#if RC_USE_DOUBLE
#define RC_REAL double
#define RC_MASK long
typedef rc_camera_f64 rc_camera;
typedef rc_sphere_f64 rc_sphere;
typedef rc_light_f64 rc_light;
#else
#define RC_REAL float
#define RC_MASK int
typedef rc_camera_f32 rc_camera;
typedef rc_sphere_f32 rc_sphere;
typedef rc_light_f32 rc_light;
#endif

/* Fast mode takes the textbook roots and one Newton step fewer. It keeps sqrt and the
 * division rather than native_sqrt/native_divide: their precision is the
 * implementation's, and Intel's CPU runtime gives a vectorised and a scalar call site
 * different results, so the tiled and all-spheres kernels would no longer agree bit for
 * bit. They cost PoCL few instructions (docs/experiments.md). */
#if RC_FAST
#define RC_TEXTBOOK_ROOTS 1
#else
#define RC_TEXTBOOK_ROOTS 0
#endif

/* For the few functions the compiler's heuristics leave as calls, whose vector arguments
 * and results then pass through memory (every vector register is caller-saved). Not in
 * an unoptimised build. Workaround (Oclgrind 21.10): there inlining leaves intrinsics that
 * it cannot run. */
#if defined(__clang__) && defined(__OPTIMIZE__)
#define RC_ALWAYS_INLINE __attribute__((always_inline))
#else
#define RC_ALWAYS_INLINE
#endif
/* For the few long functions that are better one copy than many. */
#if defined(__clang__)
#define RC_NEVER_INLINE __attribute__((noinline))
#else
#define RC_NEVER_INLINE
#endif

#define RC_CAT_(a, b) a##b
#define RC_CAT(a, b) RC_CAT_(a, b)

#if RC_LANES == 1
#define RC_VTYPE(t) t
#else
#define RC_VTYPE(t) RC_CAT(t, RC_LANES)
#endif

typedef RC_REAL real_t;
typedef RC_VTYPE(RC_REAL) vreal;
typedef RC_VTYPE(RC_MASK) vmask;
typedef RC_VTYPE(uint) vuint;

#define to_vreal RC_CAT(convert_, RC_VTYPE(RC_REAL))
#define to_vuint RC_CAT(convert_, RC_VTYPE(uint))
#define to_vmask RC_CAT(convert_, RC_VTYPE(RC_MASK))

/* Lane k holds k: the column offset of each lane within the work-item's run. */
#if RC_LANES == 1
#define RC_LANE_INDEX ((vmask)(0))
#define RC_STORE(value, ptr) (*(ptr) = (value))
#define RC_LOAD(ptr) (*(ptr))
#elif RC_LANES == 2
#define RC_LANE_INDEX ((vmask)(0, 1))
#elif RC_LANES == 4
#define RC_LANE_INDEX ((vmask)(0, 1, 2, 3))
#elif RC_LANES == 8
#define RC_LANE_INDEX ((vmask)(0, 1, 2, 3, 4, 5, 6, 7))
#elif RC_LANES == 16
#define RC_LANE_INDEX ((vmask)(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15))
#else
#error "RC_LANES must be 1, 2, 4, 8 or 16"
#endif
#if RC_LANES > 1
#define RC_STORE(value, ptr) RC_CAT(vstore, RC_LANES)((value), 0, (ptr))
#define RC_LOAD(ptr) RC_CAT(vload, RC_LANES)(0, (ptr))
#define RC_ANY(mask) lanes_any(mask)
#else
/* a scalar comparison gives 1, not -1, and any() reads the sign bit */
#define RC_ANY(mask) ((mask) != 0)
#endif

/* A 3-vector that is the same for every lane (eye, sphere centre, light) ... */
typedef struct {
    real_t x, y, z;
} uvec3;

/* ... and a 3-vector with one value per lane (ray direction, normal), kept as three
 * registers rather than a float3 so that every operation is a full-width vector op. */
typedef struct {
    vreal x, y, z;
} lvec3;

/* The scene's data is in RC_REAL already (see raycaster_types.h). */
uvec3 uvec3_load(__constant const RC_REAL* v)
{
    uvec3 r = {(real_t)v[0], (real_t)v[1], (real_t)v[2]};
    return r;
}

uvec3 uvec3_sub(uvec3 a, uvec3 b)
{
    uvec3 r = {a.x - b.x, a.y - b.y, a.z - b.z};
    return r;
}

real_t uvec3_dot(uvec3 a, uvec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

vreal lvec3_dot(lvec3 a, lvec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

vreal lvec3_dot_uniform(lvec3 a, uvec3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* a + s * b */
lvec3 lvec3_madd(lvec3 a, vreal s, lvec3 b)
{
    lvec3 r = {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
    return r;
}

lvec3 lvec3_scale(lvec3 a, vreal s)
{
    lvec3 r = {a.x * s, a.y * s, a.z * s};
    return r;
}

lvec3 lvec3_select(lvec3 keep, lvec3 take, vmask where)
{
    lvec3 r = {select(keep.x, take.x, where), select(keep.y, take.y, where),
               select(keep.z, take.z, where)};
    return r;
}

/* 1 in each lane of `m` that is set, whether masks are -1 (vectors) or 1 (scalars). */
vmask lanes_set(vmask m)
{
    return select((vmask)(0), (vmask)(1), m);
}

lvec3 lvec3_uniform(uvec3 a)
{
    lvec3 r = {(vreal)(a.x), (vreal)(a.y), (vreal)(a.z)};
    return r;
}

#if RC_LANES > 1
/* Whether any lane's mask is set (its sign bit, as any() reads it), whether all are, the
 * largest lane and the lanes' sum. PoCL's any() and all() move every lane to a scalar
 * register and test it; folding halves takes four vector steps instead. */
typedef RC_CAT(RC_MASK, 2) rc_mask2;
typedef RC_CAT(RC_MASK, 4) rc_mask4;
typedef RC_CAT(RC_MASK, 8) rc_mask8;

#if RC_LANES == 16
#define RC_FOLD_TO_8(m, op) op((m).lo, (m).hi)
#else
#define RC_FOLD_TO_8(m, op) (m)
#endif
#if RC_LANES >= 8
#define RC_FOLD_TO_4(m, op) op(RC_FOLD_TO_8(m, op).lo, RC_FOLD_TO_8(m, op).hi)
#else
#define RC_FOLD_TO_4(m, op) (m)
#endif
#if RC_LANES >= 4
#define RC_FOLD_TO_2(m, op) op(RC_FOLD_TO_4(m, op).lo, RC_FOLD_TO_4(m, op).hi)
#else
#define RC_FOLD_TO_2(m, op) (m)
#endif
#define RC_OR(a, b) ((a) | (b))
#define RC_AND(a, b) ((a) & (b))

/* RC_MASK_REDUCTIONS (from the host, on PoCL): use clang's reductions where it has them.
 * Workaround (rusticl, Mesa 22.3): not on drivers that go through SPIR-V, whose
 * translator refuses them. */
#if RC_MASK_REDUCTIONS && defined(__has_builtin)
#if __has_builtin(__builtin_reduce_or) && __has_builtin(__builtin_reduce_and) && \
    __has_builtin(__builtin_reduce_max)
#define RC_REDUCE_BUILTINS 1
#endif
#endif

#ifdef RC_REDUCE_BUILTINS
/* Clang's reductions (clang 14 and later): of a comparison's mask, LLVM tests the mask
 * register itself (kortestw on AVX-512), where the fold below moves it to a vector and
 * takes ten instructions; its largest lane in fewer steps than the fold's. */
int lanes_any(vmask m)
{
    return __builtin_reduce_or(m) < 0;
}

int lanes_all(vmask m)
{
    return __builtin_reduce_and(m) < 0;
}

RC_MASK lanes_max(vmask m)
{
    return __builtin_reduce_max(m);
}
#else
int lanes_any(vmask m)
{
    const rc_mask2 m2 = RC_FOLD_TO_2(m, RC_OR);
    return (m2.x | m2.y) < 0;
}

int lanes_all(vmask m)
{
    const rc_mask2 m2 = RC_FOLD_TO_2(m, RC_AND);
    return (m2.x & m2.y) < 0;
}

RC_MASK lanes_max(vmask m)
{
    const rc_mask2 m2 = RC_FOLD_TO_2(m, max);
    return max(m2.x, m2.y);
}
#endif
#define RC_ADD(a, b) ((a) + (b))

/* The sum of the lanes, folded in halves: the same order on every driver. */
real_t lanes_sum(vreal v)
{
    const RC_CAT(RC_REAL, 2) v2 = RC_FOLD_TO_2(v, RC_ADD);
    return v2.x + v2.y;
}

/* The largest lane of `v`, NaN only where every lane is. */
real_t lanes_largest(vreal v)
{
    const RC_CAT(RC_REAL, 2) v2 = RC_FOLD_TO_2(v, fmax);
    return fmax(v2.x, v2.y);
}
#define RC_ALL(mask) lanes_all(mask)
#else
#define RC_ALL(mask) ((mask) != 0)
#define lanes_max(m) (m)
#define lanes_sum(v) (v)
#define lanes_largest(v) (v)
#endif

/* 1/sqrt(x) without a division. PoCL's rsqrt and native_rsqrt are both a square root and
 * a division, the slowest instructions of the frame; this is the classic integer estimate
 * (relative error under 3.5%) refined by Newton steps y (3 - x y^2) / 2, each of which
 * squares the error: 1.8e-3, 4.7e-6, then float's own rounding. Precise mode takes three
 * steps (the 1/255 tests and the hard cases hold), fast mode two. With AVX-512
 * (kernels/avx512.cl) the estimate is rsqrt14's, within 2^-14, and one step reaches
 * float's rounding in either mode. For x > 0 only, which is all it is given. In fp64 the
 * built-in is used. */
#define RC_RSQRT_MAGIC 0x5f3759df

vreal rsqrt_newton_step(vreal y, vreal half_x)
{
    return y * ((real_t)1.5f - half_x * y * y);
}

vreal rsqrt_without_division(vreal x)
{
#if RC_USE_DOUBLE
    return rsqrt(x);
#elif RC_AVX512
    return rsqrt_newton_step(avx512_rsqrt_estimate(x), (real_t)0.5f * x);
#else
    const vreal half_x = (real_t)0.5f * x;
    const vreal y = RC_CAT(as_, RC_VTYPE(float))((vmask)(RC_RSQRT_MAGIC) -
                                                 (RC_CAT(as_, RC_VTYPE(int))(x) >> 1));
    const vreal y2 = rsqrt_newton_step(rsqrt_newton_step(y, half_x), half_x);
#if RC_FAST
    return y2;
#else
    return rsqrt_newton_step(y2, half_x);
#endif
#endif
}

lvec3 lvec3_normalize(lvec3 a)
{
    return lvec3_scale(a, rsqrt_without_division(lvec3_dot(a, a)));
}
