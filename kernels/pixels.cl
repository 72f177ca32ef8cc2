/* Writing a work-item's pixels: RGBA8, each channel clamp(rho, 0, 1) rounded to 8 bits. */

#include "shading.cl"

/* One channel's level before the conversion truncates it to its byte: clamped to [0, 1],
 * scaled to 8 bits, plus a half so that truncating rounds. One definition for a lane's
 * vector and for a scalar, so that a uniform colour packed as a scalar (store_background)
 * is the byte every lane would give. */
#define RC_CHANNEL_LEVEL(value)                                                                    \
    (clamp((value), (real_t)0, (real_t)1) * (real_t)RC_CHANNEL_MAX + (real_t)0.5)

/* The channels' bytes as one RGBA8 pixel (or a vector of them), alpha opaque. */
#define RC_RGBA8(r, g, b) ((r) | ((g) << 8) | ((b) << 16) | ((uint)RC_ALPHA_OPAQUE << 24))

vuint channel_byte(vreal value)
{
    return to_vuint(RC_CHANNEL_LEVEL(value));
}

uint uniform_channel_byte(real_t value)
{
    return (uint)RC_CHANNEL_LEVEL(value);
}

vuint packed_pixels(lvec3 rho)
{
    return RC_RGBA8(channel_byte(rho.x), channel_byte(rho.y), channel_byte(rho.z));
}

/* One aligned vector store: `out` is a work-item's first pixel, and rows are padded to a
 * multiple of RC_LANES in a buffer aligned to at least a vector (the device's base
 * alignment, or the host frame's page), so it is aligned to RC_LANES pixels. vstore is
 * for any alignment, and PoCL splits it into three stores. */
void store_pixels(lvec3 rho, __global uint* out)
{
    *(__global vuint*)out = packed_pixels(rho);
}

/* Every pixel of the work-item the background. Packed as a scalar and then spread to the
 * lanes: PoCL neither hoists the camera's loads out of its work-item loop nor
 * drops the 16-lane clamps, conversions and shifts of packing a uniform colour, which
 * weigh on the AS4 frame at 4K, three quarters of whose tiles are empty
 * (docs/experiments.md). */
void store_background(__constant const rc_camera* cam, __global uint* out)
{
    const uint pixel = RC_RGBA8(uniform_channel_byte((real_t)cam->background[0]),
                                uniform_channel_byte((real_t)cam->background[1]),
                                uniform_channel_byte((real_t)cam->background[2]));
    *(__global vuint*)out = (vuint)(pixel);
}

/* 32-bit lane masks for selecting pixels (fp64 modes' masks are 64-bit). */
#define to_pixel_mask RC_CAT(convert_, RC_VTYPE(int))

/* Only the lanes `where`; the others keep what `out` holds. */
void store_pixels_where(lvec3 rho, vmask where, __global uint* out)
{
    const vuint kept = RC_LOAD(out);
    RC_STORE(select(kept, packed_pixels(rho), to_pixel_mask(where)), out);
}

/* The first pixel of work-item (column0, row): RC_LANES pixels from there on. */
__global uint* work_item_pixels(__global uint* pixels, uint row_pitch, uint column0, uint row)
{
    return pixels + (size_t)row * row_pitch + column0;
}
