// The pixels of a drag's tiles, and of the lanes the record pass names in them
// (kernels/drag_terms.cl's spans), as the rectangles the viewer uploads.
#include "host/errors.h"
#include "host/render/tile_subset.h"

#include <gtest/gtest.h>

namespace rc {
namespace {

constexpr std::int32_t kNone = -1;

// A 40x20 image in 16x16 tiles: 3 columns (the last 8 wide) and 2 rows (the top 4 high).
TileSubset subsetOf(std::vector<std::uint32_t> tiles, unsigned lanes)
{
    return {TileGrid(40, 20, {16, 16}), std::move(tiles), lanes};
}

// Work-item (x, y) of the subset's tile `slot`: its two span entries.
void setSpan(std::vector<std::int32_t>& spans, const TileSubset& s, std::size_t slot, int x, int y,
             std::int32_t first, std::int32_t last)
{
    const std::size_t across = std::size_t(s.grid.tile.width) / s.lanes;
    const std::size_t item = slot * s.workItemsPerTile() + std::size_t(y) * across + std::size_t(x);
    spans[TileSubset::kSpanEntries * item] = first;
    spans[TileSubset::kSpanEntries * item + 1] = last;
}

TEST(TileSubset, RectangleHoldsEveryTileWithTheSmallerEdgeTiles)
{
    EXPECT_EQ(subsetOf({0}, 16).rectangle(), (PixelRect{0, 0, 16, 16}));
    EXPECT_EQ(subsetOf({2}, 16).rectangle(), (PixelRect{32, 0, 40, 16}));     // 8 wide
    EXPECT_EQ(subsetOf({4, 5}, 16).rectangle(), (PixelRect{16, 16, 40, 20})); // 4 high
    EXPECT_EQ(subsetOf({0, 5}, 4).rectangle(), (PixelRect{0, 0, 40, 20}));
    EXPECT_TRUE(subsetOf({}, 4).rectangle().empty());
}

TEST(TileSubset, SpansGiveThePixelsTheyName)
{
    const TileSubset s = subsetOf({1, 3}, 4); // tile 1 at (16, 0), tile 3 at (0, 16)
    std::vector<std::int32_t> spans(TileSubset::kSpanEntries * s.workItemCount(), kNone);
    EXPECT_TRUE(s.rectangleOfSpans(spans).empty());

    setSpan(spans, s, 0, 1, 2, 1, 2); // tile 1, columns 16 + 4 + [1, 2], row 2
    EXPECT_EQ(s.rectangleOfSpans(spans), (PixelRect{21, 2, 23, 3}));
    setSpan(spans, s, 1, 0, 3, 0, 0); // tile 3, column 0, row 16 + 3
    EXPECT_EQ(s.rectangleOfSpans(spans), (PixelRect{0, 2, 23, 20}));
}

TEST(TileSubset, WorkItemsPastTheImageAreIgnoredAndLanesClipped)
{
    const TileSubset s = subsetOf({2, 5}, 4); // the right column: 8 pixels wide
    std::vector<std::int32_t> spans(TileSubset::kSpanEntries * s.workItemCount(), kNone);
    setSpan(spans, s, 0, 3, 0, 0, 3); // columns 44..47: past the image's 40, whatever it says
    setSpan(spans, s, 1, 0, 5, 0, 3); // row 21: past the image's 20
    EXPECT_TRUE(s.rectangleOfSpans(spans).empty());

    const TileSubset wide = subsetOf({2}, 16); // one work-item over columns 32..47
    std::vector<std::int32_t> one(TileSubset::kSpanEntries * wide.workItemCount(), kNone);
    setSpan(one, wide, 0, 0, 0, 6, 11); // lanes 6..11: columns 38..43, clipped to 40
    EXPECT_EQ(wide.rectangleOfSpans(one), (PixelRect{38, 0, 40, 1}));
}

TEST(TileSubset, SpansOfAnotherSizeAreRefused)
{
    const TileSubset s = subsetOf({0}, 16);
    EXPECT_THROW(s.rectangleOfSpans(std::vector<std::int32_t>(3, kNone)), RuntimeFailure);
}

} // namespace
} // namespace rc
