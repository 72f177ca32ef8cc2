// Shadow rays towards a point light, found by their direction from the light
// (kernels/light_lists.cl): a cube map around each point light, n cells a side on each
// of its six faces, each cell listing every sphere whose cone seen from the
// light, widened for the kernel's rounding, meets the cell's, ascending by the sphere's
// nearest distance from the light (rounded down, below the distance between the float
// positions the kernel takes too), then by index. A shadow ray from a hit p
// can only be blocked by a sphere that meets the segment from the light to p, so by one in
// the cell of p's direction from the light, no farther from the light than p: the lists
// give the every-sphere loop's answer, bit for bit. Camera-independent, built once per
// scene, in double, by descending each face's quadtree of cell blocks (each block bounded
// by a cone) with each sphere's cone.
#pragma once

#include "host/scene/scene.h"
#include "kernels/raycaster_types.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace rc {

struct LightLists {
    // First two words per point light, in the scene's order: its cube map's cells a side n
    // (0: no lists, as it casts no shadows or no resolution keeps them within the budget)
    // and where its 6 n^2 + 1 cell offsets start in this array; then those offsets, cell c's
    // entries being [offsets[start + c], offsets[start + c + 1]).
    std::vector<std::uint32_t> offsets;
    std::vector<rc_tile_entry> entries;
};

inline constexpr int kCubeFaces = 6;
inline constexpr int kLightHeaderWords = RC_LIGHT_HEADER_WORDS;
// A light's cube map starts at the power of two nearest above sqrt(spheres) cells a side
// (docs/performance.md, *Shadows and mirrors*, has the measurement),
// within these bounds, and halves while its lists pass the budget.
inline constexpr int kFewestLightCells = 8;
inline constexpr int kMostLightCells = 256;
// The budget: a light's lists hold at most this many entries per sphere beyond one per cell
// (a sphere around the light fills every cell), and all lights' entries at most
// `max_entry_bytes`. A light that no resolution keeps within it takes the BVH or the loop.
inline constexpr std::size_t kMostLightEntriesPerSphere = 64;

// The cells a side a light's cube map starts at, for `spheres` spheres.
int finestLightCells(std::size_t spheres);

// `finest` (0: finestLightCells), a power of two, is where each light's map starts.
LightLists buildLightLists(const Scene& scene, std::size_t max_entry_bytes = SIZE_MAX,
                           int finest = 0);

// The cells of one light's cube map, n a side.
std::size_t lightCellsPerLight(int cells_per_side);

} // namespace rc
