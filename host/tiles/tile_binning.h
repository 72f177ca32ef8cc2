// Per-tile sphere lists: for each screen tile, the spheres whose silhouette can touch it,
// found conservatively in double from bounding cones (host/tiles/tile_cone_tree.h), so that a
// kernel walking only its tile's list computes the very pixels of the all-spheres loop.
// Computed once per scene, camera and image size; never per frame.
#pragma once

#include "host/scene/scene.h"
#include "host/tiles/tile_grid.h"
#include "kernels/raycaster_types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rc {

// How far the kernel's float rounding can move what it sees, so the bounds can leave
// room for it. The renderer picks one for the arithmetic its program is built with.
struct BinningTolerance {
    double relative = 0;           // rounding of positions, relative to the coordinates
    double depth_relative = 0;     // of a hit's t, relative to |e - c| + r
    bool cancelling_roots = false; // the textbook discriminant b^2 - c (fast mode)

    static BinningTolerance wellConditionedFloat(); // the precise kernels' (and double's)
    static BinningTolerance textbookFloat();        // fast mode's: cancelling roots
};

struct TileLists {
    TileGrid grid;
    std::vector<std::uint32_t> offsets;   // tile k's entries are [offsets[k], offsets[k+1])
    std::vector<rc_tile_entry> entries;   // each tile's in ascending nearest_t, then index
    std::uint64_t pixel_sphere_pairs = 0; // sum over tiles of pixels x list length
    // The same, counting in each tile only the entries before the point where the early
    // exit must stop every ray (an estimate for the cost rule; the kernel decides itself).
    std::uint64_t pixel_sphere_tests = 0;
    // The tiles whose lists hold the edited sphere, ascending: all a change of the edited sphere's
    // material can change.
    std::vector<std::uint32_t> edited_sphere_tiles;

    std::size_t listLength(std::size_t tile) const { return offsets[tile + 1] - offsets[tile]; }
};

// The lists for `scene` seen through its camera at the grid's image size. Throws
// RuntimeFailure, before allocating them, when they would exceed `max_entries`. The
// early-exit estimate (pixel_sphere_tests) costs a walk of every list; it is only made
// where pixel_sphere_pairs exceeds `estimate_above`, and is pixel_sphere_pairs otherwise.
TileLists binSpheres(const Scene& scene, const TileGrid& grid, const BinningTolerance& tolerance,
                     std::size_t max_entries, std::uint64_t estimate_above = 0);

// The angular margin (radians) the kernel's float rays need: their rounding, relative to
// the camera's coordinates.
double rayAngularMargin(const Camera& camera, const BinningTolerance& tolerance);

} // namespace rc
