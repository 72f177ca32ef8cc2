#include "host/render/tile_subset.h"

#include "host/errors.h"

#include <algorithm>

namespace rc {

namespace {

constexpr std::int32_t kNoLane = -1;

} // namespace

PixelRect TileSubset::rectangle() const
{
    PixelRect all;
    for (const std::uint32_t t : tiles) {
        const int tx = int(t % std::uint32_t(grid.columns)),
                  ty = int(t / std::uint32_t(grid.columns));
        const int x0 = tx * grid.tile.width, y0 = ty * grid.tile.height;
        all = all.merged({x0, y0, x0 + grid.tileWidth(tx), y0 + grid.tileHeight(ty)});
    }
    return all;
}

PixelRect TileSubset::rectangleOfSpans(const std::vector<std::int32_t>& spans) const
{
    if (spans.size() != kSpanEntries * workItemCount())
        throw RuntimeFailure("internal: " + std::to_string(spans.size()) + " span entries for " +
                             std::to_string(workItemCount()) + " work-items");
    const std::size_t across = std::size_t(grid.tile.width) / lanes;
    PixelRect taken;
    for (std::size_t item = 0; item < workItemCount(); ++item) {
        const std::int32_t first = spans[kSpanEntries * item],
                           last = spans[kSpanEntries * item + 1];
        if (first == kNoLane)
            continue;
        const std::uint32_t tile = tiles[item / workItemsPerTile()];
        const int row = int(tile / std::uint32_t(grid.columns)) * grid.tile.height +
                        int(item / across % std::size_t(grid.tile.height));
        const int column0 = int(tile % std::uint32_t(grid.columns)) * grid.tile.width +
                            int(item % across) * int(lanes);
        if (row >= grid.image_height || column0 >= grid.image_width)
            continue;
        taken = taken.merged(
            {column0 + first, row, std::min(grid.image_width, column0 + last + 1), row + 1});
    }
    return taken;
}

} // namespace rc
