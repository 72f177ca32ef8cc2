/* Where the scene's arrays live. __constant is the fast path where the device's constant
 * memory holds them (the host checks CL_DEVICE_MAX_CONSTANT_BUFFER_SIZE and passes
 * RC_SPHERES_CONSTANT / RC_LIGHTS_CONSTANT); otherwise __global, so any sphere count the
 * host can hold runs on any device. The camera block is small and always __constant. */

#include "raycaster_types.h"
#include "lanes.cl"
#if RC_SPHERES_CONSTANT
#define RC_SPHERE_SPACE __constant
#else
#define RC_SPHERE_SPACE __global
#endif
#if RC_LIGHTS_CONSTANT
#define RC_LIGHT_SPACE __constant
#else
#define RC_LIGHT_SPACE __global
#endif

/* How many spheres the all-spheres loops walk: the build constant where the program was
 * built for a small scene (the loops are then unrolled), else the kernel's argument. */
int scene_sphere_count(uint sphere_count)
{
#ifdef RC_SPHERE_COUNT
    return RC_SPHERE_COUNT;
#else
    return (int)sphere_count;
#endif
}

uvec3 sphere_vec3(RC_SPHERE_SPACE const RC_REAL* v)
{
    uvec3 r = {(real_t)v[0], (real_t)v[1], (real_t)v[2]};
    return r;
}

uvec3 light_vec3(RC_LIGHT_SPACE const RC_REAL* v)
{
    uvec3 r = {(real_t)v[0], (real_t)v[1], (real_t)v[2]};
    return r;
}

/* The remainders of kernels/raycaster_types.h's rc_*_lo, which are always __global. */
uvec3 remainder_vec3(__global const float* v)
{
    uvec3 r = {(real_t)v[0], (real_t)v[1], (real_t)v[2]};
    return r;
}
