// The screen cut into tiles: the unit of per-tile sphere lists. Tile (tx, ty) covers pixel
// columns [tx * tile_width, min(width, (tx + 1) * tile_width)) and rows likewise (row 0 at
// the bottom, as the camera counts them); edge tiles of sizes that do not divide are
// smaller. Tiles are numbered row-major from the bottom left.
#pragma once

#include <cstddef>

namespace rc {

// Every kernel lane count (1..16) divides a tile's width, so a work-item never straddles
// two tiles.
inline constexpr int kTileWidthMultiple = 16;

struct TileSize {
    int width = 16;
    int height = 16;

    bool operator==(const TileSize&) const = default;
};

struct TileGrid {
    int image_width = 0, image_height = 0;
    TileSize tile;
    int columns = 0, rows = 0; // tiles across and up

    TileGrid() = default;
    TileGrid(int width, int height, TileSize size)
        : image_width(width), image_height(height), tile(size),
          columns((width + size.width - 1) / size.width),
          rows((height + size.height - 1) / size.height)
    {
    }

    std::size_t tileCount() const { return std::size_t(columns) * std::size_t(rows); }
    std::size_t index(int tx, int ty) const { return std::size_t(ty) * columns + tx; }

    // Pixels of tile (tx, ty), smaller at the right and top edges.
    int tileWidth(int tx) const
    {
        return tx + 1 < columns ? tile.width : image_width - tx * tile.width;
    }
    int tileHeight(int ty) const
    {
        return ty + 1 < rows ? tile.height : image_height - ty * tile.height;
    }
};

// Throws UsageError unless the width is a positive multiple of kTileWidthMultiple and the
// height is positive (both at most kMaxTileSide).
void validateTileSize(TileSize size);
inline constexpr int kMaxTileSide = 1024;

} // namespace rc
