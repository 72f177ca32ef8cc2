/* Writing a work-item's pixels: RGBA8, each channel clamp(rho, 0, 1) rounded to 8 bits. */

vuint channel_byte(vreal value)
{
    const vreal clamped = clamp(value, (vreal)(0), (vreal)(1));
    return to_vuint(clamped * (real_t)RC_CHANNEL_MAX + (real_t)0.5);
}

/* channel_byte of one value, the same operations on a scalar: the same byte as every lane
 * of channel_byte((vreal)(value)). */
uint uniform_channel_byte(real_t value)
{
    const real_t clamped = clamp(value, (real_t)0, (real_t)1);
    return (uint)(clamped * (real_t)RC_CHANNEL_MAX + (real_t)0.5);
}

vuint packed_pixels(lvec3 rho)
{
    return channel_byte(rho.x) | (channel_byte(rho.y) << 8) | (channel_byte(rho.z) << 16) |
           (vuint)(RC_ALPHA_OPAQUE << 24);
}

/* One aligned vector store: `out` is a work-item's first pixel, and rows are padded to a
 * multiple of RC_LANES in a buffer aligned to at least a vector (the device's base
 * alignment, or the host frame's page), so it is aligned to RC_LANES pixels. vstore is
 * for any alignment, and PoCL split it into three stores. */
void store_pixels(lvec3 rho, __global uint* out)
{
    *(__global vuint*)out = packed_pixels(rho);
}

/* Every pixel of the work-item the background. Packed as a scalar and then spread to the
 * lanes: PoCL neither hoists the camera's loads out of its work-item loop nor
 * drops the 16-lane clamps, conversions and shifts of packing a uniform colour, which
 * cost about 5% of the AS4 frame at 4K, where three quarters of the tiles are empty. */
void store_background(__constant const rc_camera* cam, __global uint* out)
{
    const uint pixel = uniform_channel_byte((real_t)cam->background[0]) |
                       (uniform_channel_byte((real_t)cam->background[1]) << 8) |
                       (uniform_channel_byte((real_t)cam->background[2]) << 16) |
                       ((uint)RC_ALPHA_OPAQUE << 24);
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
