// The per-tile sphere lists against exact geometry, in double: every sphere that a pixel's
// exact ray hits (at any t > 0, not only the nearest) must be in that pixel's tile's list,
// with a nearest_t no greater than the hit's t; lists are sorted front to back; and what
// cannot be seen is left out. Plus the hard geometry of docs/spec.md, *Hard cases*, and the
// limits.
#include "covering_scenes.h"
#include "host/errors.h"
#include "host/reference/reference.h"
#include "host/tiles/tile_binning.h"
#include "host/tiles/tile_list_split.h"
#include "random_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <set>

namespace rc {
namespace {

constexpr std::size_t kNoLimit = std::size_t(1) << 30;
const BinningTolerance kFloatTolerance = BinningTolerance::wellConditionedFloat();

TileLists bin(const Scene& scene, int width, int height, TileSize tile = {16, 16})
{
    return binSpheres(scene, TileGrid(width, height, tile), kFloatTolerance, kNoLimit);
}

// The smallest t > 0 at which the exact ray of pixel (i, j) meets sphere `s`, if any.
std::optional<double> exactHit(const Scene& scene, const Sphere& s, int w, int h, int i, int j)
{
    const Vec3 e = scene.camera.eye;
    const Vec3 d = normalize(referenceViewportPoint(scene.camera, w, h, i, j) - e);
    const Vec3 f = e - s.center;
    const double b = -dot(d, f);
    const double disc = b * b - (dot(f, f) - s.radius * s.radius);
    if (disc < 0)
        return std::nullopt;
    const double root = std::sqrt(disc);
    if (b + root <= 0)
        return std::nullopt;
    return b - root > 0 ? b - root : b + root;
}

std::set<std::uint32_t> listOf(const TileLists& lists, int i, int j)
{
    const TileGrid& g = lists.grid;
    const std::size_t t = g.index(i / g.tile.width, j / g.tile.height);
    std::set<std::uint32_t> out;
    for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k)
        out.insert(lists.entries[k].sphere);
    return out;
}

float nearestOf(const TileLists& lists, int i, int j, std::uint32_t sphere)
{
    const TileGrid& g = lists.grid;
    const std::size_t t = g.index(i / g.tile.width, j / g.tile.height);
    for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k)
        if (lists.entries[k].sphere == sphere)
            return lists.entries[k].nearest_t;
    return NAN;
}

// Every exact hit is listed, with a lower bound on its t. Returns the number of hits.
int expectConservative(const Scene& scene, const TileLists& lists)
{
    const int w = lists.grid.image_width, h = lists.grid.image_height;
    int hits = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const auto listed = listOf(lists, i, j);
            for (std::uint32_t k = 0; k < scene.spheres.size(); ++k) {
                const auto t = exactHit(scene, scene.spheres[k], w, h, i, j);
                if (!t)
                    continue;
                ++hits;
                if (!listed.count(k)) {
                    ADD_FAILURE() << "pixel (" << i << ", " << j << ") hits spheres[" << k
                                  << "] at t " << *t << " but its tile does not list it";
                    return hits;
                }
                EXPECT_LE(nearestOf(lists, i, j, k), *t) << "spheres[" << k << "]";
            }
        }
    return hits;
}

Vec3 viewportAt(const Camera& c, double u, double v)
{
    return (1 - u) * ((1 - v) * c.lower_left + v * c.upper_left) +
           u * ((1 - v) * c.lower_right + v * c.upper_right);
}

// Like expectConservative, but for rays anywhere between a tile's pixel centres (random,
// seeded), which finds a bound that is too tight long before pixel centres happen to.
void expectConservativeBetweenPixels(const Scene& scene, const TileLists& lists, int samples)
{
    const TileGrid& g = lists.grid;
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> unit(0, 1);
    const Vec3 e = scene.camera.eye;
    for (int ty = 0; ty < g.rows; ++ty)
        for (int tx = 0; tx < g.columns; ++tx) {
            const std::size_t t = g.index(tx, ty);
            std::set<std::uint32_t> listed;
            for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k)
                listed.insert(lists.entries[k].sphere);
            const double i0 = tx * g.tile.width + 0.5, j0 = ty * g.tile.height + 0.5;
            const double i_span = g.tileWidth(tx) - 1, j_span = g.tileHeight(ty) - 1;
            for (int n = 0; n < samples; ++n) {
                const double u = (i0 + i_span * unit(rng)) / g.image_width;
                const double v = (j0 + j_span * unit(rng)) / g.image_height;
                const Vec3 d = normalize(viewportAt(scene.camera, u, v) - e);
                for (std::uint32_t k = 0; k < scene.spheres.size(); ++k) {
                    const Sphere& s = scene.spheres[k];
                    const Vec3 f = e - s.center;
                    const double b = -dot(d, f);
                    const double disc = b * b - (dot(f, f) - s.radius * s.radius);
                    if (disc < 0 || b + std::sqrt(disc) <= 0 || listed.count(k))
                        continue;
                    ADD_FAILURE() << "a ray of tile (" << tx << ", " << ty << ") hits spheres[" << k
                                  << "], which its list lacks";
                    return;
                }
            }
        }
}

void expectSortedFrontToBack(const TileLists& lists)
{
    for (std::size_t t = 0; t < lists.grid.tileCount(); ++t)
        for (std::uint32_t k = lists.offsets[t] + 1; k < lists.offsets[t + 1]; ++k) {
            const auto& a = lists.entries[k - 1];
            const auto& b = lists.entries[k];
            ASSERT_TRUE(a.nearest_t < b.nearest_t ||
                        (a.nearest_t == b.nearest_t && a.sphere < b.sphere))
                << "tile " << t << " entry " << k;
        }
}

Scene oneSphere(Vec3 center, double radius)
{
    Scene s = as4Scene();
    s.spheres.resize(1);
    s.spheres[0].center = center;
    s.spheres[0].radius = radius;
    return s;
}

TEST(TileBinning, As4ListsHoldEveryHitAndLittleElse)
{
    const Scene scene = as4Scene();
    for (const auto& [w, h] : {std::pair{512, 512}, std::pair{37, 11}, std::pair{1, 1}}) {
        const TileLists lists = bin(scene, w, h);
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        expectConservative(scene, lists);
        expectConservativeBetweenPixels(scene, lists, 200);
        expectSortedFrontToBack(lists);
    }
    // Most of the AS4 image is background: most tiles must be empty.
    const TileLists lists = bin(scene, 512, 512);
    std::size_t empty = 0;
    for (std::size_t t = 0; t < lists.grid.tileCount(); ++t)
        empty += lists.listLength(t) == 0;
    EXPECT_GT(double(empty) / lists.grid.tileCount(), 0.6);
    EXPECT_LT(double(lists.pixel_sphere_pairs) / (512.0 * 512 * 3), 0.15);
}

TEST(TileBinning, RandomScenesWithBilinearViewportsAreConservative)
{
    for (unsigned seed = 1; seed <= 12; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        test::RandomSceneShape shape;
        shape.spheres = 150;
        shape.eye_inside_one = seed % 3 == 0;
        const Scene scene = test::randomManySphereScene(seed, shape);
        const TileSize tile = seed % 2 ? TileSize{16, 16} : TileSize{32, 8};
        const TileLists lists = bin(scene, 61, 45, tile);
        EXPECT_GT(expectConservative(scene, lists), 0);
        expectConservativeBetweenPixels(scene, lists, 2000);
        expectSortedFrontToBack(lists);
        // and they prune: far fewer tests than every sphere at every pixel
        EXPECT_LT(double(lists.pixel_sphere_pairs) / (61.0 * 45 * scene.spheres.size()), 0.7);
    }
}

TEST(TileBinning, EyeInsideOrOnASphereListsItEverywhere)
{
    for (const double radius : {2.0, 1.0}) { // the eye inside, then exactly on the surface
        const Scene scene = oneSphere({1, 0, 0}, radius);
        const TileLists lists = bin(scene, 100, 70);
        for (std::size_t t = 0; t < lists.grid.tileCount(); ++t)
            ASSERT_EQ(lists.listLength(t), 1u) << "radius " << radius << " tile " << t;
        EXPECT_EQ(lists.entries[0].nearest_t, -INFINITY);
    }
}

TEST(TileBinning, SphereWhollyBehindTheEyeIsInNoTile)
{
    const TileLists lists = bin(oneSphere({0.3, 0.2, 5}, 2), 64, 64);
    EXPECT_TRUE(lists.entries.empty());
}

TEST(TileBinning, SphereStraddlingTheEyePlaneIsBinnedWhereItShows)
{
    const Scene scene = oneSphere({1.0, 0, -0.3}, 1); // beside the eye, across its plane
    const TileLists lists = bin(scene, 64, 64);
    EXPECT_GT(expectConservative(scene, lists), 0);
    EXPECT_GT(lists.entries.size(), 0u);
    EXPECT_LT(lists.entries.size(), lists.grid.tileCount()); // not everywhere: the right side
}

TEST(TileBinning, HugeSphereBelowCoversTheLowerTilesOnly)
{
    const Scene scene = oneSphere({0, -1e5 - 1, -10}, 1e5); // a ground 1 unit below the eye
    const TileLists lists = bin(scene, 96, 96);
    EXPECT_GT(expectConservative(scene, lists), 0);
    const TileGrid& g = lists.grid;
    EXPECT_EQ(lists.listLength(g.index(0, 0)), 1u);          // bottom row sees the ground
    EXPECT_EQ(lists.listLength(g.index(0, g.rows - 1)), 0u); // top row sees the sky
}

// A sphere whose silhouette ends exactly on a tile edge, and one just past a tile corner:
// the tiles across the edge/corner may be listed (the margin) but those touched must be.
TEST(TileBinning, SilhouetteOnATileBoundaryAndGrazingACorner)
{
    // AS4 camera, 64x64, 16x16 tiles: the viewport plane z = -3 spans [-1, 1]; the tile
    // edge at column 32 is x = 0. A sphere at z = -30 whose silhouette touches x = 0.
    const double z = -30, x_center = 0.5;
    const double dist = std::sqrt(x_center * x_center + z * z);
    const double tangent_radius = dist * std::sin(std::atan2(x_center, -z));
    for (const double scale : {1.0, 1 - 1e-9, 1 + 1e-9}) {
        const Scene scene = oneSphere({x_center, 0, z}, tangent_radius * scale);
        const TileLists lists = bin(scene, 64, 64);
        expectConservative(scene, lists);
    }
    // grazing the corner shared by tiles (1,1), (2,1), (1,2), (2,2): the point (0, 0, -3)
    const Scene corner = oneSphere({0.02, 0.02, -3}, 0.0282842712);
    expectConservative(corner, bin(corner, 64, 64));
}

TEST(TileBinning, EdgeTilesOfSizesThatDoNotDivide)
{
    const TileGrid g(37, 11, {16, 8});
    EXPECT_EQ(g.columns, 3);
    EXPECT_EQ(g.rows, 2);
    EXPECT_EQ(g.tileWidth(2), 5);
    EXPECT_EQ(g.tileHeight(1), 3);
    const Scene scene = as4Scene();
    const TileLists lists = binSpheres(scene, g, kFloatTolerance, kNoLimit);
    expectConservative(scene, lists);
    std::uint64_t pixels = 0;
    for (int ty = 0; ty < g.rows; ++ty)
        for (int tx = 0; tx < g.columns; ++tx)
            pixels += std::uint64_t(g.tileWidth(tx)) * g.tileHeight(ty);
    EXPECT_EQ(pixels, 37u * 11u);
}

TEST(TileBinning, OnePixelAndSixteenThousandWideImages)
{
    const Scene scene = as4Scene();
    const TileLists one = bin(scene, 1, 1);
    ASSERT_EQ(one.grid.tileCount(), 1u);
    expectConservative(scene, one);
    const TileLists wide = bin(scene, 16384, 3);
    EXPECT_EQ(wide.grid.columns, 1024);
    expectConservative(scene, wide);
}

// An image far wider than its viewport's aspect makes each tile a sliver of the view:
// 1/256 of its width, all of its height. The circle around a sliver reaches across half
// the view; the tile's edge planes do not, so a row of spheres one behind another lands
// in the tiles it shows in, not in half of them.
TEST(TileBinning, SliverTilesListOnlyWhatTheirEdgePlanesAdmit)
{
    Scene stack = as4Scene();
    stack.spheres.clear();
    constexpr int kSpheres = 200;
    for (int k = 0; k < kSpheres; ++k)
        stack.spheres.push_back(
            oneSphere({0.01 * k, 0.02 * (k % 7), -10 - 1.5 * k}, 0.5).spheres.front());
    const TileLists lists = bin(stack, 4096, 16);
    ASSERT_EQ(lists.grid.columns, 256);
    expectConservative(stack, lists);
    expectConservativeBetweenPixels(stack, lists, 200);
    // each sphere spans at most a tenth of the view across, so of its 256 tiles
    const double tiles_per_sphere = double(lists.entries.size()) / kSpheres;
    EXPECT_LT(tiles_per_sphere, 0.1 * 256) << tiles_per_sphere;

    for (unsigned seed = 1; seed <= 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Scene scene = test::randomManySphereScene(seed);
        const TileLists wide = bin(scene, 4096, 16);
        expectConservative(scene, wide);
        expectConservativeBetweenPixels(scene, wide, 200);
    }
}

TEST(TileBinning, ListsThatWouldNotFitAreRefusedWithTheReason)
{
    const Scene scene = oneSphere({0, 0, 0}, 5); // around the eye: in every tile
    try {
        binSpheres(scene, TileGrid(256, 256, {16, 16}), kFloatTolerance, 100);
        FAIL() << "expected a refusal";
    } catch (const RuntimeFailure& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("256x256"), std::string::npos) << what;
        EXPECT_NE(what.find("100 entries"), std::string::npos) << what;
    }
    // 256 tiles fit a limit of 256 exactly
    EXPECT_EQ(binSpheres(scene, TileGrid(256, 256, {16, 16}), kFloatTolerance, 256).entries.size(),
              256u);
}

TEST(TileBinning, FastModeBoundsLeaveRoomForItsCancellingRoots)
{
    const Scene scene = oneSphere({0, 0, -1e4}, 1);
    const auto precise = bin(scene, 512, 512);
    const auto fast = binSpheres(scene, TileGrid(512, 512, {16, 16}),
                                 BinningTolerance::textbookFloat(), kNoLimit);
    EXPECT_GE(fast.entries.size(), precise.entries.size());
    EXPECT_LT(fast.entries[0].nearest_t, precise.entries[0].nearest_t);
}

// The cost rule's estimate of the tests left after the early exit: behind a sphere that
// covers a whole tile, entries that start beyond its farthest hit are not counted; around
// the eye (no tile is covered from outside) every entry is.
TEST(TileBinning, EarlyExitEstimateCountsOnlyEntriesBeforeACoveringSphere)
{
    const Scene front = test::coveringStack(8);
    const TileLists stacked = bin(front, 64, 48);
    EXPECT_EQ(stacked.pixel_sphere_pairs, 8u * 64 * 48);
    EXPECT_EQ(stacked.pixel_sphere_tests, 1u * 64 * 48);

    Scene around = front;
    for (std::size_t k = 0; k < around.spheres.size(); ++k) {
        around.spheres[k].center = {0.01 * double(k), 0, -0.5};
        around.spheres[k].radius = 5 + double(k);
    }
    const TileLists nested = bin(around, 64, 48);
    EXPECT_EQ(nested.entries.front().nearest_t, -INFINITY); // a hit can come at any t > 0
    EXPECT_EQ(nested.pixel_sphere_tests, 8u * 64 * 48);
}

TEST(TileBinning, TileSizesAreValidated)
{
    EXPECT_NO_THROW(validateTileSize({16, 1}));
    EXPECT_NO_THROW(validateTileSize({64, 64}));
    EXPECT_THROW(validateTileSize({8, 8}), UsageError);
    EXPECT_THROW(validateTileSize({24, 8}), UsageError);
    EXPECT_THROW(validateTileSize({16, 0}), UsageError);
    EXPECT_THROW(validateTileSize({2048, 16}), UsageError);
}

} // namespace
} // namespace rc

namespace rc {
namespace {

// The two parts hold each tile's entries once, the marked ones apart, each part in the
// list's front-to-back order.
TEST(TileListSplit, PartitionsEachTileKeepingItsOrder)
{
    test::RandomSceneShape shape;
    shape.spheres = 150;
    const Scene scene = test::randomManySphereScene(5, shape);
    const TileLists lists = bin(scene, 61, 45);
    std::vector<bool> marks(scene.spheres.size());
    for (std::size_t k = 0; k < marks.size(); k += 3)
        marks[k] = true;
    const SplitTileLists split = splitByPath(lists, marks);
    const std::size_t tiles = lists.offsets.size() - 1;
    ASSERT_EQ(split.offsets.size(), tiles + 1);
    ASSERT_EQ(split.extended_offsets.size(), tiles + 1);
    std::size_t marked_entries = 0;
    for (std::size_t t = 0; t < tiles; ++t) {
        std::vector<std::uint32_t> plain, extended;
        for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k)
            (marks[lists.entries[k].sphere] ? extended : plain).push_back(lists.entries[k].sphere);
        std::vector<std::uint32_t> got_plain, got_extended;
        for (std::uint32_t k = split.offsets[t]; k < split.offsets[t + 1]; ++k)
            got_plain.push_back(split.entries[k].sphere);
        for (std::uint32_t k = split.extended_offsets[t]; k < split.extended_offsets[t + 1]; ++k)
            got_extended.push_back(split.extended_entries[k].sphere);
        EXPECT_EQ(got_plain, plain) << "tile " << t;
        EXPECT_EQ(got_extended, extended) << "tile " << t;
        marked_entries += extended.size();
    }
    EXPECT_GT(marked_entries, 0u);
    EXPECT_EQ(split.entries.size() + split.extended_entries.size(), lists.entries.size());
    // no marks: every entry stays in the float part
    EXPECT_EQ(splitByPath(lists, {}).entries.size(), lists.entries.size());
}

} // namespace
} // namespace rc
