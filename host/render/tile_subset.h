// Some of a grid's tiles, as render_tile_subset walks them (kernels/tile_frame.cl): the
// work-item with global ids (x, y, slot) covers `lanes` pixels of row y of tile
// tiles[slot], from its column x * lanes on. A drag redraws the tiles whose lists hold
// the edited sphere, and uploads only the pixels where the edited sphere turned out to be nearest.
#pragma once

#include "host/render/pixel_rect.h"
#include "host/tiles/tile_grid.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rc {

struct TileSubset {
    // entries per work-item in the spans the record pass writes: its first and last lane
    static constexpr std::size_t kSpanEntries = 2;

    TileGrid grid;
    std::vector<std::uint32_t> tiles;
    unsigned lanes = 1; // pixels per work-item, dividing the tile width

    std::size_t workItemsPerTile() const
    {
        return std::size_t(grid.tile.width / int(lanes)) * std::size_t(grid.tile.height);
    }
    std::size_t workItemCount() const { return tiles.size() * workItemsPerTile(); }

    // Every pixel of the tiles, as one rectangle.
    PixelRect rectangle() const;

    // The pixels the spans name, as one rectangle. `spans` holds two entries per work-item
    // in the order of the global ids, the first and the last of its lanes taken (-1 and -1
    // where none is); work-items past the image's edge are ignored.
    PixelRect rectangleOfSpans(const std::vector<std::int32_t>& spans) const;
};

} // namespace rc
