/* Plain structs and constants shared by the host (C++) and the kernels (OpenCL C).
 *
 * Everything is built from scalars and arrays of them so that the layout is identical
 * on both sides: no float3 (16 bytes in OpenCL C), no pointers, no padding that one
 * compiler would add and the other would not. The host static_asserts the sizes.
 */
#ifndef RAYCASTER_TYPES_H
#define RAYCASTER_TYPES_H

/* The scene's layout, declared once for float and once for double scene data (the fp64
 * kernel needs its inputs in fp64 too: a viewport 1e-5 wide at distance 1 does not
 * survive being rounded to float). Suffix _f32 or _f64.
 *
 * Camera: the eye and the bilinear viewport P(u,v) = p00 + u*pu + v*pv + u*v*puv, which
 * is the assignment's formula (4) with the corners multiplied out on the host.
 * A directional light stores the unit vector towards the light (-d/|d|); a point light
 * stores its position. Directional lights come first in the buffer. */
#define RC_SCENE_TYPES(real, suffix)                                                               \
    typedef struct rc_camera##suffix {                                                             \
        real eye[4];                                                                               \
        real p00[4];        /* LL */                                                               \
        real pu[4];         /* LR - LL */                                                          \
        real pv[4];         /* UL - LL */                                                          \
        real puv[4];        /* LL - LR - UL + UR (zero for a parallelogram) */                     \
        real ambient[4];    /* sum of the scene's ambient lights */                                \
        real background[4]; /* colour of a ray that hits nothing */                                \
    } rc_camera##suffix;                                                                           \
    typedef struct rc_sphere##suffix {                                                             \
        real center[3];                                                                            \
        real radius;                                                                               \
        real color[3];                                                                             \
        real ka;                                                                                   \
        real kd;                                                                                   \
        real ks;                                                                                   \
        real ksp;                                                                                  \
        real ksm;                                                                                  \
    } rc_sphere##suffix;                                                                           \
    typedef struct rc_light##suffix {                                                              \
        real vec[4];                                                                               \
        real color[3];                                                                             \
        real shadows; /* 1: casts shadows (kernels/trace.cl), 0: lights what it faces */           \
    } rc_light##suffix;

RC_SCENE_TYPES(float, _f32)
#if !defined(__OPENCL_VERSION__)
RC_SCENE_TYPES(double, _f64)
#elif RC_USE_DOUBLE
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
RC_SCENE_TYPES(double, _f64)
#endif

/* What a float kernel adds for the spheres beyond float (RC_EXTENDED, kernels/
 * extended_real.cl): the remainder value - (float)value of each input those spheres need,
 * as a float, so that hi + lo holds the double to about 48 bits. Only the float kernels
 * read these; the host fills them for every kernel. */
typedef struct rc_camera_lo {
    float eye[4];
    float p00[4];
    float pu[4];
    float pv[4];
    float puv[4];
} rc_camera_lo;
typedef struct rc_sphere_lo {
    float center[3];
    float radius;
    unsigned int extended; /* 1: this sphere takes the extended path, 0: plain float */
} rc_sphere_lo;
typedef struct rc_light_lo {
    float vec[4]; /* a point light's position; zero for a directional light */
} rc_light_lo;

/* RC_EXTENDED's values: which arithmetic the extended path uses. */
#define RC_EXTENDED_NONE 0
#define RC_EXTENDED_FLOAT_FLOAT 1
#define RC_EXTENDED_FP64 2

/* One sphere of a tile's list: its index and the nearest ray parameter t at which any ray
 * can hit it (a lower bound, rounded down, with room for the kernel's rounding). A
 * tile's list is sorted by nearest_t, so a ray whose hit so far lies before an entry's
 * nearest_t cannot be changed by that entry or any after it. */
typedef struct rc_tile_entry {
    unsigned int sphere;
    float nearest_t;
} rc_tile_entry;

/* A node of the secondary rays' BVH (host/accel/bvh.h): its box, and either its right
 * child (an inner node, count 0; the left child is the node after it, and lies lower along
 * `axis`, 0 to 2, than the right) or the first of its spheres in the leaf order and their
 * count (a leaf). */
typedef struct rc_bvh_node {
    float lo[3];
    unsigned int first;
    float hi[3];
    unsigned short count;
    unsigned short axis;
} rc_bvh_node;
/* The words before the point lights' cell offsets, per light (host/accel/light_lists.h):
 * its cells a side (0: no lists) and where its offsets start. */
#define RC_LIGHT_HEADER_WORDS 2
/* The traversal stack's entries: the deepest tree the builder makes. */
#define RC_BVH_STACK 64

/* Output pixels are RGBA8 packed little-endian into one uint: r | g<<8 | b<<16 | a<<24. */
#define RC_ALPHA_OPAQUE 255u
#define RC_CHANNEL_MAX 255.0f

/* Reals per sphere in a tracing program's mirror array: kr (r, g, b) and a zero. */
#define RC_MIRROR_REALS 4

/* What a tracing program counts of each frame's rays, in this order (its eye rays are one
 * per pixel, which the host knows). */
#define RC_RAY_KIND_SHADOW 0
#define RC_RAY_KIND_REFLECTED 1
#define RC_RAY_KINDS 2

/* The kernels' names. */
#define RC_KERNEL_NAME "render_frame"
#define RC_TILE_KERNEL_NAME "render_tiles"
#define RC_TILE_SUBSET_KERNEL_NAME "render_tile_subset"

/* The passes of a drag's frames: render_tile_subset's (kernels/tile_frame.cl,
 * kernels/drag_terms.cl), and a traced program's frame kernels' (kernels/traced_drag.cl) */
#define RC_PASS_RENDER 0u
#define RC_PASS_RECORD 1u
#define RC_PASS_RESHADE 2u

/* What a drag keeps of each pixel, in reals (kernels/drag_terms.cl): with one or two
 * lights, each light's max(l.n, 0) and highlight log; otherwise the three diffuse sums and
 * each light's highlight log (the fewer of the two). */
#define RC_DRAG_KEEPS_LAMBERTS(lights) ((lights) >= 1 && (lights) <= 2)
#define RC_DRAG_TERM_COUNT(lights) (RC_DRAG_KEEPS_LAMBERTS(lights) ? 2 * (lights) : 3 + (lights))

/* The sphere a drag edits (its ksm and ksp are the edited_ksm, edited_ksp arguments): a build
 * option (host/render/program_config.h), sphere 1 where none is given. */
#ifndef RC_EDITED_SPHERE
#define RC_EDITED_SPHERE 0
#endif

/* What a traced program's drag keeps of a work-item whose paths meet the edited sphere
 * (kernels/traced_drag.cl), in lanes-wide rows of reals: the rest of its colour (3), then
 * for each of at most RC_TRACED_DRAG_HITS hits on the edited sphere along a path, the
 * path's weight there (3) and each light's max(l.n, 0) and highlight log (2 per light). */
#define RC_TRACED_DRAG_HITS 1
#define RC_TRACED_DRAG_ROWS(lights) (3 + RC_TRACED_DRAG_HITS * (3 + 2 * (lights)))
/* A work-item's entry in the slot index, where it keeps no slot: */
#define RC_DRAG_NO_EDITED_HIT (-1) /* no path of it meets the edited sphere */
#define RC_DRAG_RETRACE (-2)       /* more hits than a slot keeps, or no slot was left */
/* The rectangle of the work-items that meet it: x0, y0, x1, y1 (pixels/rows). */
#define RC_DRAG_RECT_ENTRIES 4

#endif
