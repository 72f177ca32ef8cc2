/* Oclgrind 21.10 (Debian, built on LLVM 14), --uninitialized: a shufflevector result lane
 * whose mask value is 11 is reported as uninitialized, whatever the data. Its Uninitialized
 * plugin tests each mask value against llvm::Value::UndefValueVal, a value-kind number that
 * is 11 in LLVM 14, instead of against the undef mask element (-1). See README.md. */

/* Three lanes of a and lane B_LANE of b. Clang makes this one shufflevector of a and b with
 * the mask <0, 1, 2, 8 + B_LANE>: B_LANE=3 (mask value 11) is reported, B_LANE=4 (12) is
 * not, though b is host-written and fully initialised either way. */
#ifndef B_LANE
#define B_LANE 3
#endif
__kernel void pick(__global const int* in, __global int* out)
{
    const int8 a = vload8(0, in);
    const int8 b = vload8(1, in);
    vstore4((int4)(a.s0, a.s1, a.s2, b[B_LANE]), 0, out);
}

/* kernels/lanes.cl's lanes_any() at 16 lanes: .hi of an int16 is the mask <8 ... 15>, which
 * holds 11, so every RC_ANY/RC_ALL at 16 lanes branches on a "poisoned" value. */
__kernel void any16(__global const int* in, __global int* out)
{
    const int16 m = vload16(0, in);
    const int8 m8 = m.lo | m.hi;
    const int4 m4 = m8.lo | m8.hi;
    const int2 m2 = m4.lo | m4.hi;
    out[0] = (m2.x | m2.y) < 0;
}
