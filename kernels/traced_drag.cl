/* A drag's frames in a traced program. A right-drag changes the edited sphere's ksm and ksp
 * and nothing else, so no ray changes: not the paths, not their weights, not which lights
 * a hit sees. A path's colour is kept in two sums (trace_paths), what its hits on the
 * edited sphere add and what the rest adds, so that a drag can replace the first alone:
 *   RC_PASS_RENDER: a whole frame, as every frame outside a drag;
 *   RC_PASS_RECORD: the same frame, and for each work-item whose paths meet the edited
 *     sphere, a slot of what the material does not change: the rest's sum, and at each
 *     such hit the path's weight, each light's max(l.n, 0) (-1 where a shadow hides the
 *     light) and its highlight log (the drag's first frame, once per camera and size);
 *   RC_PASS_RESHADE: only those work-items, their edited sums made again from the slot:
 *     no ray, no intersection. Work-items with more hits on the edited sphere than a slot
 *     keeps, or none left to them, trace their paths again instead.
 * The result is bit-identical to a whole frame's: the same functions on the same values,
 * summed in the same order. The record pass casts a shadow ray from every hit on the
 * edited sphere, lit or not, since a new exponent can light what the old one did not.
 * Memory (host/render/traced_drag.h): an index entry per work-item of the frame
 * (`slot_of_item`), slots for at most `capacity` work-items, the next free slot, and the
 * rectangle of the pixels the drag changes. */

#include "pixels.cl"

/* Where a traced frame keeps what a drag needs (RC_PASS_RECORD), or reads it from. */
typedef struct {
    __global int* slot_of_item;
    __global real_t* slots;
    uint capacity;
    __global uint* next_slot;
    __global int* rect;
    uint pass;
} drag_memory;

#if RC_TRACE

#define RC_KEPT_HIT_ROWS (3 + 2 * RC_LIGHT_COUNT)
#define RC_KEPT_ROWS RC_TRACED_DRAG_ROWS(RC_LIGHT_COUNT)
#define RC_ROW_WEIGHT(h) (3 + (h) * RC_KEPT_HIT_ROWS)
#define RC_ROW_LAMBERT(h, k) (RC_ROW_WEIGHT(h) + 3 + (k))
#define RC_ROW_HIGHLIGHT(h, k) (RC_ROW_WEIGHT(h) + 3 + RC_LIGHT_COUNT + (k))
#define RC_HIDDEN_LAMBERT (-1) /* max(l.n, 0) is never negative */
#define RC_NO_HIT_WEIGHT (-1)  /* nor is a path's weight, a product of kr */

/* What the drag's frames need of the lights at one hit: each light's max(l.n, 0), or
 * RC_HIDDEN_LAMBERT where it is hidden, and its highlight log. */
typedef struct {
    vreal lambert[RC_LIGHT_COUNT];
    vreal highlight[RC_LIGHT_COUNT];
} kept_lights;

/* The edited sphere's hits along each lane's path, as far as a slot keeps them. */
typedef struct {
    vmask hits; /* how many, past RC_TRACED_DRAG_HITS too */
    lvec3 weight[RC_TRACED_DRAG_HITS];
    kept_lights lights[RC_TRACED_DRAG_HITS];
} kept_hits;

lvec3 lvec3_filled(real_t value)
{
    lvec3 r = {(vreal)(value), (vreal)(value), (vreal)(value)};
    return r;
}

lvec3 lvec3_mul(lvec3 a, lvec3 b)
{
    lvec3 r = {a.x * b.x, a.y * b.y, a.z * b.z};
    return r;
}

lvec3 lvec3_add_where(lvec3 a, lvec3 b, vmask where)
{
    lvec3 r = {select(a.x, a.x + b.x, where), select(a.y, a.y + b.y, where),
               select(a.z, a.z + b.z, where)};
    return r;
}

/* A path's sum gains, in the lanes `where`, what a hit shows (`direct`) times the path's
 * weight there. One function for the frames and the drag's reshading, so both round alike. */
lvec3 add_path_share(lvec3 sum, lvec3 weight, lvec3 direct, vmask where)
{
    return lvec3_add_where(sum, lvec3_mul(weight, direct), where);
}

/* A path's colour from its two sums: what its hits on the edited sphere add, and the rest. */
lvec3 path_colour(lvec3 rest, lvec3 edited)
{
    lvec3 r = {rest.x + edited.x, rest.y + edited.y, rest.z + edited.z};
    return r;
}

void kept_hits_none(kept_hits* kept)
{
    kept->hits = (vmask)(0);
    for (int h = 0; h < RC_TRACED_DRAG_HITS; ++h) {
        kept->weight[h] = lvec3_filled((real_t)RC_NO_HIT_WEIGHT);
        for (int k = 0; k < RC_LIGHT_COUNT; ++k)
            kept->lights[h].lambert[k] = kept->lights[h].highlight[k] = (vreal)(0);
    }
}

/* The hits of `edited` lanes, with the path's `weight` and the lights `seen`. */
void keep_hit(kept_hits* kept, vmask edited, lvec3 weight, const kept_lights* seen)
{
    for (int h = 0; h < RC_TRACED_DRAG_HITS; ++h) {
        const vmask here = edited & (kept->hits == (vmask)(h));
        if (!RC_ANY(here))
            continue;
        kept->weight[h] = lvec3_select(kept->weight[h], weight, here);
        for (int k = 0; k < RC_LIGHT_COUNT; ++k) {
            kept->lights[h].lambert[k] =
                select(kept->lights[h].lambert[k], seen->lambert[k], here);
            kept->lights[h].highlight[k] =
                select(kept->lights[h].highlight[k], seen->highlight[k], here);
        }
    }
    kept->hits += lanes_set(edited);
}

/* Row `row` of slot `slot`. */
__global real_t* slot_row(__global real_t* slots, int slot, int row)
{
    return slots + ((size_t)slot * RC_KEPT_ROWS + (size_t)row) * RC_LANES;
}

void store_row(vreal value, __global real_t* slots, int slot, int row)
{
    RC_STORE(value, slot_row(slots, slot, row));
}

vreal load_row(__global const real_t* slots, int slot, int row)
{
    return RC_LOAD(slot_row((__global real_t*)slots, slot, row));
}

/* This work-item's entry in the slot index: its place in the frame, row-major. */
size_t drag_item_of(uint column0, uint row, uint row_pitch)
{
    return (size_t)row * (row_pitch / RC_LANES) + column0 / RC_LANES;
}

/* The pixels of this work-item join the rectangle a drag changes. */
void note_changed(__global int* rect, uint column0, uint row)
{
    atomic_min(&rect[0], (int)column0);
    atomic_min(&rect[1], (int)row);
    atomic_max(&rect[2], (int)(column0 + RC_LANES));
    atomic_max(&rect[3], (int)(row + 1));
}

/* The record pass's end of a work-item: its slot, or why it has none. This and the other
 * functions here that take the drag's memory or a material by pointer are inlined: as
 * calls they keep the entry kernel's trace_inputs in memory, in every pass
 * (kernels/trace.cl, shade_traced). */
RC_ALWAYS_INLINE void keep_work_item(const drag_memory* drag, const kept_hits* kept, lvec3 rest,
                                     size_t item, uint column0, uint row)
{
    if (!RC_ANY(kept->hits > (vmask)(0))) {
        drag->slot_of_item[item] = RC_DRAG_NO_EDITED_HIT;
        return;
    }
    note_changed(drag->rect, column0, row);
    const int slot = RC_ANY(kept->hits > (vmask)(RC_TRACED_DRAG_HITS))
                         ? RC_DRAG_RETRACE
                         : (int)atomic_inc(drag->next_slot);
    if (slot == RC_DRAG_RETRACE || (uint)slot >= drag->capacity) {
        drag->slot_of_item[item] = RC_DRAG_RETRACE;
        return;
    }
    drag->slot_of_item[item] = slot;
    store_row(rest.x, drag->slots, slot, 0);
    store_row(rest.y, drag->slots, slot, 1);
    store_row(rest.z, drag->slots, slot, 2);
    for (int h = 0; h < RC_TRACED_DRAG_HITS; ++h) {
        store_row(kept->weight[h].x, drag->slots, slot, RC_ROW_WEIGHT(h));
        store_row(kept->weight[h].y, drag->slots, slot, RC_ROW_WEIGHT(h) + 1);
        store_row(kept->weight[h].z, drag->slots, slot, RC_ROW_WEIGHT(h) + 2);
        if (!RC_ANY(kept->weight[h].x != (real_t)RC_NO_HIT_WEIGHT))
            continue; /* never read */
        for (int k = 0; k < RC_LIGHT_COUNT; ++k) {
            store_row(kept->lights[h].lambert[k], drag->slots, slot, RC_ROW_LAMBERT(h, k));
            store_row(kept->lights[h].highlight[k], drag->slots, slot, RC_ROW_HIGHLIGHT(h, k));
        }
    }
}

/* light k's max(l.n, 0) and highlight at a hit, as shade_traced has them, from what was kept */
void add_kept_light(light_sums* sums, vreal kept_lambert, vreal highlight, vreal ksp,
                    uvec3 intensity)
{
    const vmask hidden = kept_lambert == (vreal)(RC_HIDDEN_LAMBERT);
    add_diffuse(sums, select(kept_lambert, (vreal)(0), hidden), intensity);
    add_specular(sums, select(power_from_log2(highlight, ksp), (vreal)(0), hidden), intensity);
}

/* The colour the edited sphere adds along each lane's path, from slot `slot`. */
RC_ALWAYS_INLINE lvec3 edited_sum_from(__constant const rc_camera* cam,
                                       RC_SPHERE_SPACE const rc_sphere* spheres,
                                       RC_LIGHT_SPACE const rc_light* lights,
                                       const lane_material* m, __global const real_t* slots,
                                       int slot)
{
    lvec3 sum = lvec3_filled((real_t)0);
    for (int h = 0; h < RC_TRACED_DRAG_HITS; ++h) {
        const lvec3 weight = {load_row(slots, slot, RC_ROW_WEIGHT(h)),
                              load_row(slots, slot, RC_ROW_WEIGHT(h) + 1),
                              load_row(slots, slot, RC_ROW_WEIGHT(h) + 2)};
        const vmask hit = weight.x != (vreal)(RC_NO_HIT_WEIGHT);
        if (!RC_ANY(hit))
            break; /* a lane's hits fill the first slots first */
        light_sums sums = light_sums_zero();
        for (int k = 0; k < RC_LIGHT_COUNT; ++k)
            add_kept_light(&sums, load_row(slots, slot, RC_ROW_LAMBERT(h, k)),
                           load_row(slots, slot, RC_ROW_HIGHLIGHT(h, k)), m->ksp,
                           light_vec3(lights[k].color));
        sum = add_path_share(sum, weight, combine_shading(cam, m, &sums), hit);
    }
    return sum;
}

/* In a drag's RC_PASS_RESHADE, the work-item from (column0, row): 1 where it is done
 * (reshaded, or nothing of it changes), 0 where it traces its paths again, as in every
 * other pass. */
RC_ALWAYS_INLINE int reshaded(__constant const rc_camera* cam,
                              RC_SPHERE_SPACE const rc_sphere* spheres,
                              RC_LIGHT_SPACE const rc_light* lights, const drag_memory* drag,
                              real_t edited_ksm, real_t edited_ksp, uint column0, uint row,
                              uint row_pitch, __global uint* out)
{
    if (drag->pass != RC_PASS_RESHADE)
        return 0;
    const int slot = drag->slot_of_item[drag_item_of(column0, row, row_pitch)];
    if (slot == RC_DRAG_NO_EDITED_HIT)
        return 1;
    if (slot == RC_DRAG_RETRACE)
        return 0;
    const lane_material m = edited_sphere_material(spheres, edited_ksm, edited_ksp);
    const lvec3 rest = {load_row(drag->slots, slot, 0), load_row(drag->slots, slot, 1),
                        load_row(drag->slots, slot, 2)};
    store_pixels(path_colour(rest, edited_sum_from(cam, spheres, lights, &m, drag->slots, slot)),
                 out);
    return 1;
}

#endif
