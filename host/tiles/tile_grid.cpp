#include "host/tiles/tile_grid.h"

#include "host/errors.h"

#include <string>

namespace rc {

void validateTileSize(TileSize size)
{
    const auto describe = [&] {
        return std::to_string(size.width) + "x" + std::to_string(size.height);
    };
    if (size.width <= 0 || size.width > kMaxTileSide || size.width % kTileWidthMultiple != 0)
        throw UsageError("tile size " + describe() + ": the width must be a multiple of " +
                         std::to_string(kTileWidthMultiple) + " in [" +
                         std::to_string(kTileWidthMultiple) + ", " + std::to_string(kMaxTileSide) +
                         "]");
    if (size.height <= 0 || size.height > kMaxTileSide)
        throw UsageError("tile size " + describe() + ": the height must be in [1, " +
                         std::to_string(kMaxTileSide) + "]");
}

} // namespace rc
