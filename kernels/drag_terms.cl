/* A drag's frames. A right-drag changes the edited sphere's ksm and ksp and nothing else, so only
 * the pixels where the edited sphere is the nearest hit change, and of their shading only the
 * highlight's power and the specular colour S = ksm C + (1 - ksm)(1,1,1). The host runs
 * render_tile_subset (kernels/tile_frame.cl) over the tiles whose lists hold the edited sphere:
 *   RC_PASS_RENDER: those tiles rendered as render_tiles renders them;
 *   RC_PASS_RECORD: the same, and for each pixel where the edited sphere is nearest, what its
 *     shading has that ksm and ksp do not change: the diffuse light and, for each light,
 *     log2 max(r.v, 0) (the drag's first frame, once per camera and size);
 *   RC_PASS_RESHADE: only the pixels where the edited sphere is nearest, shaded again from what was
 *     recorded (every later frame of the drag): no ray, no intersection, no light vector.
 * The reshaded pixels are bit-identical to a full render's, since they run the same
 * functions (kernels/shading.cl) on the same values. Every other pixel of the frame is
 * left as it is.
 * Global size (RC_TILE_WIDTH / RC_LANES, RC_TILE_HEIGHT, tile count). `terms` holds
 * RC_DRAG_TERM_COUNT lanes-wide rows per work-item (raycaster_types.h), in the order of
 * the global ids: with one or two lights, max(l.n, 0) and the highlight log of each light
 * in turn; otherwise the diffuse sums' x, y and z, then each light's highlight log
 * (whichever is fewer rows for a drag's frames to read). Row 0 is
 * RC_NOT_EDITED_SPHERE in the lanes where the edited sphere is not the nearest hit (what it holds
 * otherwise is never negative). `spans` holds two ints per work-item (record_edited_span),
 * written by RC_PASS_RECORD. */

#include "shading.cl"
#include "pixels.cl"

#define RC_TERM_COUNT RC_DRAG_TERM_COUNT(RC_LIGHT_COUNT)
#define RC_KEEPS_LAMBERTS RC_DRAG_KEEPS_LAMBERTS(RC_LIGHT_COUNT)
#if RC_KEEPS_LAMBERTS
#define RC_TERM_LAMBERT(k) (2 * (k))
#define RC_TERM_HIGHLIGHT(k) (2 * (k) + 1)
#else
#define RC_TERM_DIFFUSE_Y 1
#define RC_TERM_DIFFUSE_Z 2
#define RC_TERM_HIGHLIGHT(k) (3 + (k))
#endif
#define RC_TERM_MARKED 0 /* the row that marks the lanes the edited sphere is not nearest in */
#define RC_NOT_EDITED_SPHERE (-1)

/* This work-item's place in `terms` and `spans`: its global ids, in order. */
size_t drag_item(void)
{
    return (get_global_id(2) * get_global_size(1) + get_global_id(1)) * get_global_size(0) +
           get_global_id(0);
}

/* Row `term` of this work-item's terms. */
__global real_t* drag_term(__global real_t* terms, uint term)
{
    return terms + (drag_item() * RC_TERM_COUNT + term) * RC_LANES;
}

/* The first and the last of this work-item's lanes where the edited sphere is nearest (-1 and -1
 * where none is), so that the host uploads only the pixels a drag changes. */
void record_edited_span(vmask on_edited, __global int* spans)
{
    const RC_MASK last = lanes_max(select((vmask)(-1), RC_LANE_INDEX, on_edited));
    const RC_MASK last_from_end =
        lanes_max(select((vmask)(-1), (vmask)(RC_LANES - 1) - RC_LANE_INDEX, on_edited));
    spans[2 * drag_item()] = last < 0 ? -1 : RC_LANES - 1 - (int)last_from_end;
    spans[2 * drag_item() + 1] = (int)last;
}

/* Row RC_TERM_MARKED: `value` where the edited sphere is nearest, the mark elsewhere. */
void store_marked_term(vreal value, vmask on_edited, __global real_t* terms)
{
    RC_STORE(select((vreal)(RC_NOT_EDITED_SPHERE), value, on_edited),
             drag_term(terms, RC_TERM_MARKED));
}

/* A work-item where the edited sphere is nowhere nearest. */
void record_no_edited_sphere(__global real_t* terms, __global int* spans)
{
    record_edited_span((vmask)(0), spans);
    RC_STORE((vreal)(RC_NOT_EDITED_SPHERE), drag_term(terms, RC_TERM_MARKED));
}

/* What a drag keeps of each lane where the edited sphere is the nearest hit, and where those lanes
 * are. */
void record_edited_sphere(RC_LIGHT_SPACE const rc_light* lights,
                         __global const rc_light_lo* lights_lo, const nearest_hit* hit, lvec3 dir,
                         __global real_t* terms, __global int* spans)
{
    const vmask on_edited = hit->sphere == (vmask)(RC_EDITED_SPHERE);
    if (!RC_ANY(on_edited)) {
        record_no_edited_sphere(terms, spans);
        return;
    }
    record_edited_span(on_edited, spans);
    const surface_view s = surface_view_of(hit, dir);
    light_sums sums = light_sums_zero();
    for (int k = 0; k < RC_LIGHT_COUNT; ++k) {
        const light_geometry g = light_geometry_of(towards_light(lights, lights_lo, k, hit), &s);
        add_diffuse(&sums, g.lambert, light_vec3(lights[k].color));
        RC_STORE(highlight_log2(g.r_dot_v), drag_term(terms, RC_TERM_HIGHLIGHT(k)));
#if RC_KEEPS_LAMBERTS
        if (k == 0)
            store_marked_term(g.lambert, on_edited, terms);
        else
            RC_STORE(g.lambert, drag_term(terms, RC_TERM_LAMBERT(k)));
#endif
    }
#if !RC_KEEPS_LAMBERTS
    store_marked_term(sums.diffuse.x, on_edited, terms);
    RC_STORE(sums.diffuse.y, drag_term(terms, RC_TERM_DIFFUSE_Y));
    RC_STORE(sums.diffuse.z, drag_term(terms, RC_TERM_DIFFUSE_Z));
#endif
}

/* The pixels where the edited sphere is nearest, from the recorded terms; the others untouched. */
void reshade_edited_sphere(__constant const rc_camera* cam,
                          RC_SPHERE_SPACE const rc_sphere* spheres,
                          RC_LIGHT_SPACE const rc_light* lights, real_t edited_ksm,
                          real_t edited_ksp, __global real_t* terms, __global uint* out)
{
    const vreal marked = RC_LOAD(drag_term(terms, RC_TERM_MARKED));
    const vmask on_edited = marked != (vreal)(RC_NOT_EDITED_SPHERE);
    if (!RC_ANY(on_edited))
        return;
    const lane_material m = edited_sphere_material(spheres, edited_ksm, edited_ksp);
    light_sums sums = light_sums_zero();
#if !RC_KEEPS_LAMBERTS
    sums.diffuse.x = marked;
    sums.diffuse.y = RC_LOAD(drag_term(terms, RC_TERM_DIFFUSE_Y));
    sums.diffuse.z = RC_LOAD(drag_term(terms, RC_TERM_DIFFUSE_Z));
#endif
    for (int k = 0; k < RC_LIGHT_COUNT; ++k) {
        const uvec3 intensity = light_vec3(lights[k].color);
#if RC_KEEPS_LAMBERTS
        add_diffuse(&sums, k == 0 ? marked : RC_LOAD(drag_term(terms, RC_TERM_LAMBERT(k))),
                    intensity);
#endif
        add_specular(&sums, power_from_log2(RC_LOAD(drag_term(terms, RC_TERM_HIGHLIGHT(k))), m.ksp),
                     intensity);
    }
    store_pixels_where(combine_shading(cam, &m, &sums), on_edited, out);
}
