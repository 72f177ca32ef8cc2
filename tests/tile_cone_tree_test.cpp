// The cone tree's shape, which is not stored but derived from the grid: expanded whole, its
// nodes fill their slots exactly once, each node's children split it in two, its leaves are
// every tile once, and a leaf's cone is the one tileCone gives. A walk's depth fits the
// stack room it asks for.
#include "host/tiles/tile_binning.h"
#include "host/tiles/tile_cone_tree.h"

#include <gtest/gtest.h>

#include <vector>

namespace rc {
namespace {

struct Shape {
    std::size_t nodes = 0, leaves = 0, deepest = 0;
};

// Walks the whole expanded tree from `index`, checking each node against its parent's
// rectangle, and counts what it finds in `seen` (slot) and `tiles` (leaf tile).
void walk(const TileConeTree& tree, std::uint32_t index, std::size_t depth, std::vector<int>& seen,
          std::vector<int>& tiles, Shape& shape)
{
    ASSERT_LT(index, seen.size());
    ++seen[index];
    ++shape.nodes;
    shape.deepest = std::max(shape.deepest, depth);
    const TileConeNode& n = tree.node(index);
    if (n.isLeaf()) {
        ++shape.leaves;
        ++tiles[tree.grid().index(n.rect.x0, n.rect.y0)];
        return;
    }
    ASSERT_TRUE(n.expanded);
    const TileRect& a = tree.node(n.children).rect;
    const TileRect& b = tree.node(n.children + 1).rect;
    EXPECT_EQ(a.tiles() + b.tiles(), n.rect.tiles());
    EXPECT_GT(a.tiles(), 0);
    EXPECT_GT(b.tiles(), 0);
    const bool split_x = a.x1 == b.x0 && a.y0 == b.y0 && a.y1 == b.y1;
    const bool split_y = a.y1 == b.y0 && a.x0 == b.x0 && a.x1 == b.x1;
    EXPECT_TRUE(split_x || split_y);
    EXPECT_EQ(a.x0, n.rect.x0);
    EXPECT_EQ(a.y0, n.rect.y0);
    EXPECT_EQ(b.x1, n.rect.x1);
    EXPECT_EQ(b.y1, n.rect.y1);
    walk(tree, n.children, depth + 1, seen, tiles, shape);
    walk(tree, n.children + 1, depth + 1, seen, tiles, shape);
}

class TileConeTreeShape : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(TileConeTreeShape, FillsEverySlotOnceAndEveryTileOnce)
{
    const auto [width, height] = GetParam();
    const Scene scene = as4Scene();
    const TileGrid grid(width, height, TileSize{});
    TileConeTree tree(scene.camera, grid,
                      rayAngularMargin(scene.camera, BinningTolerance::wellConditionedFloat()));
    tree.expandAll();
    const std::size_t tiles = grid.tileCount();
    std::vector<int> seen(2 * tiles - 1, 0), tile_hits(tiles, 0);
    Shape shape;
    walk(tree, TileConeTree::kRoot, 0, seen, tile_hits, shape);
    EXPECT_EQ(shape.nodes, 2 * tiles - 1);
    EXPECT_EQ(shape.leaves, tiles);
    for (std::size_t k = 0; k < seen.size(); ++k)
        EXPECT_EQ(seen[k], 1) << "slot " << k;
    for (std::size_t t = 0; t < tiles; ++t)
        EXPECT_EQ(tile_hits[t], 1) << "tile " << t;
    // a walk holds at most one waiting sibling per level, plus the node it expands
    EXPECT_LE(shape.deepest + 2, tree.walkStackSize());
}

INSTANTIATE_TEST_SUITE_P(Grids, TileConeTreeShape,
                         ::testing::Values(std::pair{1, 1}, std::pair{17, 5}, std::pair{512, 512},
                                           std::pair{1920, 1080}, std::pair{16384, 16},
                                           std::pair{48, 16384}, std::pair{100, 3000}));

TEST(TileConeTree, LeafConesAreTheTilesOwn)
{
    const Scene scene = as4Scene();
    const TileGrid grid(200, 120, TileSize{});
    TileConeTree tree(scene.camera, grid, 1e-6);
    tree.expandAll();
    std::vector<std::uint32_t> pending{TileConeTree::kRoot};
    while (!pending.empty()) {
        const TileConeNode& n = tree.node(pending.back());
        pending.pop_back();
        if (!n.isLeaf()) {
            pending.push_back(n.children);
            pending.push_back(n.children + 1);
            continue;
        }
        const PackedCone own = tree.tileCone(grid.index(n.rect.x0, n.rect.y0));
        EXPECT_EQ(own.axis_x, n.cone.axis_x);
        EXPECT_EQ(own.axis_y, n.cone.axis_y);
        EXPECT_EQ(own.axis_z, n.cone.axis_z);
        EXPECT_EQ(own.cos_half, n.cone.cos_half);
        EXPECT_EQ(own.sin_half, n.cone.sin_half);
    }
}

// expandAll after a walk has made part of the tree keeps what was made and makes the rest.
TEST(TileConeTree, ExpandsAllAfterPartOfItWasMade)
{
    const Scene scene = as4Scene();
    const TileGrid grid(300, 200, TileSize{});
    TileConeTree tree(scene.camera, grid, 1e-6);
    const std::uint32_t first = tree.expand(TileConeTree::kRoot);
    tree.expand(first);
    tree.expandAll();
    std::vector<int> seen(2 * grid.tileCount() - 1, 0), tile_hits(grid.tileCount(), 0);
    Shape shape;
    walk(tree, TileConeTree::kRoot, 0, seen, tile_hits, shape);
    EXPECT_EQ(shape.nodes, 2 * grid.tileCount() - 1);
    EXPECT_EQ(shape.leaves, grid.tileCount());
}

TEST(TileConeTree, ExpandsOnlyWhatIsAsked)
{
    const Scene scene = as4Scene();
    TileConeTree tree(scene.camera, TileGrid(1920, 1080, TileSize{}), 1e-6);
    EXPECT_FALSE(tree.node(TileConeTree::kRoot).expanded);
    const std::uint32_t first = tree.expand(TileConeTree::kRoot);
    EXPECT_EQ(first, 1u);
    EXPECT_TRUE(tree.node(TileConeTree::kRoot).expanded);
    EXPECT_FALSE(tree.node(first).expanded);
    EXPECT_FALSE(tree.node(first + 1).expanded);
    EXPECT_EQ(tree.expand(TileConeTree::kRoot), first); // a second call makes nothing new
}

Vec3 pixelRay(const Camera& c, const TileGrid& grid, int i, int j)
{
    const double u = (i + 0.5) / grid.image_width, v = (j + 0.5) / grid.image_height;
    return (1 - u) * ((1 - v) * c.lower_left + v * c.upper_left) +
           u * ((1 - v) * c.lower_right + v * c.upper_right) - c.eye;
}

// Every pixel centre's ray lies on the inner side of each of its tile's edge planes, and
// how many of those planes bound something (are not zero).
int checkFacesHoldTheirPixels(const Camera& camera, const TileGrid& grid)
{
    TileConeTree tree(camera, grid, 1e-6);
    int planes = 0;
    for (int ty = 0; ty < grid.rows; ++ty)
        for (int tx = 0; tx < grid.columns; ++tx) {
            const TileFaces f = tree.faces(tx, ty);
            for (const Vec3& n : f.inward) {
                planes += dot(n, n) > 0;
                for (int j = ty * grid.tile.height; j < ty * grid.tile.height + grid.tileHeight(ty);
                     ++j)
                    for (int i = tx * grid.tile.width;
                         i < tx * grid.tile.width + grid.tileWidth(tx); ++i) {
                        const Vec3 d = pixelRay(camera, grid, i, j);
                        EXPECT_GE(dot(n, d), -1e-12 * length(d))
                            << "tile " << tx << "," << ty << " pixel " << i << "," << j;
                    }
            }
        }
    return planes;
}

TEST(TileConeTree, EdgePlanesHoldEveryPixelOfTheirTile)
{
    const Scene scene = as4Scene();
    for (const auto& [w, h] :
         {std::pair{1, 1}, std::pair{37, 21}, std::pair{1024, 16}, std::pair{16, 700}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        const TileGrid grid(w, h, TileSize{});
        EXPECT_EQ(checkFacesHoldTheirPixels(scene.camera, grid), 4 * int(grid.tileCount()));
    }
    // a bilinear viewport that is not a parallelogram, seen from off its axis
    Camera bent = scene.camera;
    bent.upper_right = {1.6, 0.7, -2.2};
    bent.eye = {0.3, -0.2, 0.4};
    const TileGrid grid(90, 70, TileSize{});
    EXPECT_EQ(checkFacesHoldTheirPixels(bent, grid), 4 * int(grid.tileCount()));
}

// A viewport twisted so that grid lines cross in the view: where a line's neighbour lies
// on both of its sides, that plane bounds nothing, and the rest still hold their pixels.
TEST(TileConeTree, TwistedViewportsKeepOnlyPlanesThatHold)
{
    Camera twisted = as4Scene().camera;
    std::swap(twisted.upper_left, twisted.upper_right);
    const TileGrid grid(64, 48, TileSize{});
    const int planes = checkFacesHoldTheirPixels(twisted, grid);
    EXPECT_LT(planes, 4 * int(grid.tileCount()));
    EXPECT_GT(planes, 0);
}

} // namespace
} // namespace rc
