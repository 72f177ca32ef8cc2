// A frame's tile lists split in two by the extended path's marks: the spheres that stay
// in float and those that take the extended path, each tile's part in the same order. The
// kernel walks each part in a loop of its own, so a device that runs both sides of a
// branch (llvmpipe) pays the extended path only for the spheres that take it.
#pragma once

#include "host/tiles/tile_binning.h"

#include <vector>

namespace rc {

struct SplitTileLists {
    std::vector<std::uint32_t> offsets, extended_offsets; // both tiles + 1 long
    std::vector<rc_tile_entry> entries, extended_entries;
};

// `extended[k]` marks sphere k (an empty vector marks none).
SplitTileLists splitByPath(const TileLists& lists, const std::vector<bool>& extended);

} // namespace rc
