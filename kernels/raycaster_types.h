/* Plain structs and constants shared by the host (C++) and the kernels (OpenCL C).
 *
 * Everything is built from scalar floats and unsigned ints so that the layout is
 * identical on both sides: no float3 (16 bytes in OpenCL C), no pointers, no padding
 * that one compiler would add and the other would not. The host static_asserts sizes.
 */
#ifndef RAYCASTER_TYPES_H
#define RAYCASTER_TYPES_H

#ifndef __OPENCL_VERSION__
#include <cstdint>
typedef std::uint32_t rc_uint;
#else
typedef uint rc_uint;
#endif

/* Camera: the eye and the bilinear viewport P(u,v) = p00 + u*pu + v*pv + u*v*puv,
 * which is the assignment's formula (4) with the corners multiplied out on the host. */
typedef struct rc_camera {
    float eye[4];
    float p00[4]; /* LL */
    float pu[4];  /* LR - LL */
    float pv[4];  /* UL - LL */
    float puv[4]; /* LL - LR - UL + UR (zero for a parallelogram) */
    float ambient[4];    /* sum of the scene's ambient lights */
    float background[4]; /* colour of a ray that hits nothing */
} rc_camera;

typedef struct rc_sphere {
    float center[3];
    float radius;
    float color[3];
    float ka;
    float kd;
    float ks;
    float ksp;
    float ksm;
} rc_sphere;

/* A directional light stores the unit vector towards the light (-d/|d|);
 * a point light stores its position. Directional lights come first in the buffer. */
typedef struct rc_light {
    float vec[4];
    float color[4];
} rc_light;

/* Output pixels are RGBA8 packed little-endian into one uint: r | g<<8 | b<<16 | a<<24. */
#define RC_ALPHA_OPAQUE 255u
#define RC_CHANNEL_MAX 255.0f

/* Names of the build-time constants the host passes with -D. */
#define RC_KERNEL_NAME "render_frame"

#endif
