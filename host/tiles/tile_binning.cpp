#include "host/tiles/tile_binning.h"

#include "host/errors.h"
#include "host/tiles/tile_cone_tree.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <thread>

namespace rc {

namespace {

constexpr double kFloatUnitRoundoff = 0x1p-24;
// Slack, in units of float's rounding, for positions and for a hit's t: the kernel rounds
// a few times per value (host/render/conditioning.cpp counts 4); these leave four times that.
constexpr double kPositionRoundings = 16;
constexpr double kDepthRoundings = 256;
// Fast mode's t = b - sqrt(b^2 - c) loses up to sqrt(epsilon) of b to cancellation.
constexpr double kFastDepthRelative = 1e-3;
constexpr double kMinAngularMargin = 1e-6; // radians
// The eye's nearest distance to the viewport is estimated from its corners and centre;
// this factor covers a bilinear viewport that bulges nearer in between.
constexpr double kNearestViewportFactor = 0.5;

// |v| without overflow or underflow of the squares (|v| itself may still be infinite).
double safeLength(Vec3 v)
{
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(m > 0) || !std::isfinite(m))
        return m;
    return m * length((1 / m) * v);
}

float roundedDown(double x)
{
    float f = float(x);
    if (double(f) > x)
        f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}

// What the cone test needs of a sphere: the direction of its centre from the eye and the
// angular radius of its (slack-widened) silhouette.
struct SphereBound {
    Vec3 direction;        // unit, eye to centre
    double sin_radius = 1; // of the angular radius
    double cos_radius = 0;
    bool everywhere = false; // the eye is inside it, on it or too close: every tile
    float nearest_t = -std::numeric_limits<float>::infinity();
};

// How far the kernel's rounding of positions can move a sphere `d` from the eye.
double positionSlack(const Sphere& s, Vec3 eye, double d, const BinningTolerance& tol)
{
    return tol.relative * (s.radius + safeLength(eye) + safeLength(s.center) + d);
}

SphereBound boundOf(const Sphere& s, Vec3 eye, const BinningTolerance& tol)
{
    SphereBound b;
    const Vec3 to_center = s.center - eye;
    const double d = safeLength(to_center);
    double slack = positionSlack(s, eye, d, tol);
    if (tol.cancelling_roots)
        slack += tol.relative * (d + s.radius) / s.radius * (d + s.radius);
    const double r = s.radius + slack;
    if (!(d > r) || !std::isfinite(d) || !std::isfinite(r)) {
        b.everywhere = true;
        return b;
    }
    b.direction = (1 / d) * to_center;
    b.sin_radius = r / d;
    b.cos_radius = std::sqrt((d - r) / d * ((d + r) / d));
    b.nearest_t = roundedDown(d - r - tol.depth_relative * (d + s.radius));
    return b;
}

// Whether some ray of the cone can pass within the sphere's angular radius of its centre:
// angle(axis, centre) <= half-angle + angular radius, as cosines. An unbounded cone (axis
// 0, cos_half -1) always passes.
bool mayTouch(const PackedCone& cone, const SphereBound& b)
{
    const double cos_angle =
        cone.axis_x * b.direction.x + cone.axis_y * b.direction.y + cone.axis_z * b.direction.z;
    return cos_angle >= cone.cos_half * b.cos_radius - cone.sin_half * b.sin_radius;
}

// Whether the sphere may reach the inner side of every edge plane of a tile: n.(c - e) >=
// -r, less what the kernel's rays may stray (the margin's sine times the farthest
// distance, d + r), all over d. A sphere that passes the tile's cone can still miss its
// planes, since the cone is the circle around the tile. A zero normal always passes.
bool mayTouchFaces(const TileFaces& faces, const SphereBound& b, double sin_margin)
{
    const double reach = -(b.sin_radius + sin_margin * (1 + b.sin_radius));
    for (const Vec3& n : faces.inward)
        if (dot(n, b.direction) < reach)
            return false;
    return true;
}

// Calls visit(tile index) for every tile a bounded (not `everywhere`) sphere may touch.
// Only nodes that passed are stacked: both children of a node are tested when it is
// taken, a leaf is visited at once. `stack` holds tree.walkStackSize() indices.
template <class Visit>
void forEachTouchedTile(TileConeTree& tree, const SphereBound& b, std::vector<std::uint32_t>& stack,
                        Visit visit)
{
    if (!mayTouch(tree.node(TileConeTree::kRoot).cone, b))
        return;
    std::uint32_t* const bottom = stack.data();
    std::uint32_t* top = bottom;
    *top++ = TileConeTree::kRoot;
    while (top != bottom) {
        const std::uint32_t index = *--top;
        const TileConeNode& n = tree.node(index);
        if (n.isLeaf()) {
            if (mayTouchFaces(tree.faces(n.rect.x0, n.rect.y0), b, tree.sinMargin()))
                visit(tree.grid().index(n.rect.x0, n.rect.y0));
            continue;
        }
        const std::uint32_t first = tree.expand(index);
        const bool second_passes = mayTouch(tree.node(first + 1).cone, b);
        const bool first_passes = mayTouch(tree.node(first).cone, b);
        if (second_passes)
            *top++ = first + 1;
        if (first_passes)
            *top++ = first;
    }
}

std::string mebibytes(std::size_t entries)
{
    return std::to_string((entries * sizeof(rc_tile_entry)) >> 20) + " MiB";
}

[[noreturn]] void refuseTooManyEntries(const TileGrid& grid, std::size_t max_entries)
{
    throw RuntimeFailure(
        "the per-tile sphere lists of this scene at " + std::to_string(grid.image_width) + "x" +
        std::to_string(grid.image_height) + " need more than " + std::to_string(max_entries) +
        " entries (" + mebibytes(max_entries) +
        "), the most this device and program take: render a smaller image, or a scene with "
        "fewer spheres covering the view");
}

// `t`'s bits as an unsigned key in the order of the floats (-infinity first).
std::uint32_t depthKey(float t)
{
    std::uint32_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    return (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);
}

// Each tile's list, nearest possible hit first, ties by index, for the kernel's early exit.
// (Walking the spheres in index order rather than front to back keeps neighbours in the
// scene neighbours in the cone tree: generated and modelled scenes list spheres near one
// another together, and the walk's node loads then hit the cache.)
void sortFrontToBack(TileLists& lists)
{
    for (std::size_t t = 0; t + 1 < lists.offsets.size(); ++t)
        std::sort(lists.entries.begin() + lists.offsets[t],
                  lists.entries.begin() + lists.offsets[t + 1],
                  [](const rc_tile_entry& a, const rc_tile_entry& b) {
                      const std::uint32_t ka = depthKey(a.nearest_t), kb = depthKey(b.nearest_t);
                      return ka != kb ? ka < kb : a.sphere < b.sphere;
                  });
}

} // namespace

BinningTolerance binningToleranceFor(KernelArithmetic arithmetic)
{
    BinningTolerance t;
    t.relative = kPositionRoundings * kFloatUnitRoundoff;
    t.depth_relative = kDepthRoundings * kFloatUnitRoundoff;
    if (arithmetic == KernelArithmetic::FastFloat) {
        t.depth_relative = kFastDepthRelative;
        t.cancelling_roots = true;
    }
    return t;
}

double rayAngularMargin(const Camera& c, const BinningTolerance& tolerance)
{
    const Vec3 corners[] = {c.lower_left, c.upper_left, c.lower_right, c.upper_right};
    double scale = safeLength(c.eye);
    Vec3 centre;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : corners) {
        scale += safeLength(p);
        centre = centre + 0.25 * p;
        nearest = std::min(nearest, safeLength(p - c.eye));
    }
    nearest = kNearestViewportFactor * std::min(nearest, safeLength(centre - c.eye));
    const double margin = tolerance.relative * scale / nearest;
    return std::isfinite(margin) ? std::max(margin, kMinAngularMargin) : HUGE_VAL;
}

namespace {

// One sphere's entry before the lists are laid out: its tile (or kEveryTile) and index.
struct TouchedTile {
    std::uint32_t tile;
    std::uint32_t sphere;
};
constexpr std::uint32_t kEveryTile = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kSpheresPerWorker = 4096; // fewer are not worth a thread

// Entries a worker counts on its own before adding them to the shared total: one atomic
// add per sphere made the two workers fight over its cache line (13% of the walk at
// 100,000 spheres). A worker stops within this many entries of passing the limit.
constexpr std::size_t kEntriesPerSharedCount = 1 << 16;
constexpr std::size_t kSpheresPerSharedCount = 256;

// Finds the tiles of spheres [begin, end), in index order, adding to `total`; stops early
// once `total` passes `max_entries` (the caller then refuses the scene).
std::vector<TouchedTile> touchedTiles(TileConeTree& tree, const TileGrid& grid,
                                      const std::vector<SphereBound>& bounds, std::uint32_t begin,
                                      std::uint32_t end, std::size_t max_entries,
                                      std::atomic<std::size_t>& total)
{
    std::vector<TouchedTile> out;
    std::vector<std::uint32_t> stack(tree.walkStackSize());
    std::size_t pending = 0; // entries not yet in `total`
    std::size_t spheres = 0;
    for (std::uint32_t k = begin; k != end; ++k) {
        const SphereBound& b = bounds[k];
        if (b.everywhere) {
            out.push_back({kEveryTile, k});
            pending += grid.tileCount();
        } else {
            forEachTouchedTile(tree, b, stack, [&](std::size_t t) {
                out.push_back({std::uint32_t(t), k});
                ++pending;
            });
        }
        if (++spheres % kSpheresPerSharedCount != 0 && pending < kEntriesPerSharedCount)
            continue;
        if (total.fetch_add(pending) + pending > max_entries)
            return out;
        pending = 0;
    }
    total.fetch_add(pending);
    return out;
}

// The spheres' touched tiles, in index order, found by one worker per slice of the spheres.
// A single worker computes only the cones its walks reach; several share every cone,
// computed before they start.
std::vector<std::vector<TouchedTile>> touchedTilesInParallel(TileConeTree& tree,
                                                             const TileGrid& grid,
                                                             const std::vector<SphereBound>& bounds,
                                                             std::size_t max_entries,
                                                             std::size_t& total)
{
    const std::size_t count = bounds.size();
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = std::clamp<std::size_t>(count / kSpheresPerWorker, 1, hardware);
    std::vector<std::vector<TouchedTile>> slices(workers);
    std::atomic<std::size_t> shared_total{0};
    if (workers == 1) {
        slices[0] =
            touchedTiles(tree, grid, bounds, 0, std::uint32_t(count), max_entries, shared_total);
        total = shared_total;
        return slices;
    }
    tree.expandAll();
    std::vector<std::thread> threads;
    const std::size_t per = (count + workers - 1) / workers;
    for (std::size_t w = 0; w < workers; ++w) {
        const auto begin = std::uint32_t(std::min(count, w * per));
        const auto end = std::uint32_t(std::min(count, (w + 1) * per));
        threads.emplace_back([&, w, begin, end] {
            slices[w] = touchedTiles(tree, grid, bounds, begin, end, max_entries, shared_total);
        });
    }
    for (auto& t : threads)
        t.join();
    total = shared_total;
    return slices;
}

template <class Visit> void forEachTile(const TouchedTile& touched, std::size_t tiles, Visit visit)
{
    if (touched.tile != kEveryTile) {
        visit(touched.tile);
        return;
    }
    for (std::size_t t = 0; t < tiles; ++t)
        visit(t);
}

// A cheap necessary condition for the sphere to cover the whole cone: its (widened)
// angular radius exceeds the cone's half-angle by the angle between their axes, as
// cosines. Spheres around the eye always qualify; coveringHitBound decides.
bool mayCover(const PackedCone& cone, const SphereBound& b)
{
    if (b.everywhere)
        return true;
    if (b.sin_radius <= cone.sin_half || cone.isUnbounded())
        return false;
    const double cos_angle =
        cone.axis_x * b.direction.x + cone.axis_y * b.direction.y + cone.axis_z * b.direction.z;
    return cos_angle >= b.cos_radius * cone.cos_half + b.sin_radius * cone.sin_half;
}

// The farthest near hit t of sphere `s` over the rays of a tile's `cone`, with room for the
// kernel's rounding, where every ray of the cone surely hits `s`; infinity where not.
double coveringHitBound(const Sphere& s, Vec3 eye, const PackedCone& cone,
                        const BinningTolerance& tol)
{
    const Vec3 to_center = s.center - eye;
    const double d = safeLength(to_center);
    const double r = s.radius - positionSlack(s, eye, d, tol); // every ray meeting it meets s
    const double depth_slack = tol.depth_relative * (d + s.radius);
    const double infinity = std::numeric_limits<double>::infinity();
    if (cone.isUnbounded() || !(r > 0) || !std::isfinite(d))
        return infinity;
    if (d < r)
        return d + s.radius + depth_slack; // the eye inside: every ray leaves by the far side
    const Vec3 axis{cone.axis_x, cone.axis_y, cone.axis_z};
    const double angle_to_center = std::acos(std::clamp(dot(axis, (1 / d) * to_center), -1.0, 1.0));
    const double farthest = angle_to_center + std::atan2(cone.sin_half, cone.cos_half);
    if (farthest > std::asin(r / d))
        return infinity;
    const double across = d * std::sin(farthest);
    return d * std::cos(farthest) - std::sqrt(std::max(0.0, r * r - across * across)) + depth_slack;
}

// Entries of tile `t` a ray can reach: after a sphere that covers the whole tile has been
// tested, every ray's hit lies before its bound, so entries starting beyond are skipped.
std::size_t entriesBeforeExit(const TileLists& lists, std::size_t t, const Scene& scene,
                              const std::vector<SphereBound>& bounds, TileConeTree& tree,
                              const BinningTolerance& tol)
{
    if (lists.listLength(t) == 0)
        return 0;
    const PackedCone cone = tree.tileCone(t);
    double bound = std::numeric_limits<double>::infinity();
    std::size_t reached = 0;
    for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k) {
        const rc_tile_entry& e = lists.entries[k];
        if (double(e.nearest_t) > bound)
            break;
        ++reached;
        if (mayCover(cone, bounds[e.sphere]))
            bound = std::min(
                bound, coveringHitBound(scene.spheres[e.sphere], scene.camera.eye, cone, tol));
    }
    return reached;
}

std::uint64_t tilePixels(const TileGrid& grid, int tx, int ty)
{
    return std::uint64_t(grid.tileWidth(tx)) * std::uint64_t(grid.tileHeight(ty));
}

bool listsSphere(const TileLists& lists, std::size_t t, std::uint32_t sphere)
{
    for (std::uint32_t k = lists.offsets[t]; k < lists.offsets[t + 1]; ++k)
        if (lists.entries[k].sphere == sphere)
            return true;
    return false;
}

} // namespace

TileLists binSpheres(const Scene& scene, const TileGrid& grid, const BinningTolerance& tolerance,
                     std::size_t max_entries, std::uint64_t estimate_above)
{
    max_entries = std::min<std::size_t>(max_entries, std::numeric_limits<std::uint32_t>::max());
    TileConeTree tree(scene.camera, grid, rayAngularMargin(scene.camera, tolerance));
    std::vector<SphereBound> bounds;
    bounds.reserve(scene.spheres.size());
    for (const Sphere& s : scene.spheres)
        bounds.push_back(boundOf(s, scene.camera.eye, tolerance));

    std::size_t total = 0;
    const auto slices = touchedTilesInParallel(tree, grid, bounds, max_entries, total);
    if (total > max_entries)
        refuseTooManyEntries(grid, max_entries);

    TileLists lists;
    lists.grid = grid;
    const std::size_t tiles = grid.tileCount();
    std::vector<std::uint32_t> counts(tiles, 0);
    for (const auto& slice : slices)
        for (const TouchedTile& touched : slice)
            forEachTile(touched, tiles, [&](std::size_t t) { ++counts[t]; });
    lists.offsets.resize(tiles + 1);
    lists.offsets[0] = 0;
    for (std::size_t t = 0; t < tiles; ++t)
        lists.offsets[t + 1] = lists.offsets[t] + counts[t];
    lists.entries.resize(total);
    std::vector<std::uint32_t> cursor(lists.offsets.begin(), lists.offsets.end() - 1);
    for (const auto& slice : slices)
        for (const TouchedTile& touched : slice)
            forEachTile(touched, tiles, [&](std::size_t t) {
                lists.entries[cursor[t]++] = {touched.sphere, bounds[touched.sphere].nearest_t};
            });
    sortFrontToBack(lists);

    for (int ty = 0; ty < grid.rows; ++ty)
        for (int tx = 0; tx < grid.columns; ++tx) {
            const std::size_t t = grid.index(tx, ty);
            lists.pixel_sphere_pairs += tilePixels(grid, tx, ty) * lists.listLength(t);
            if (listsSphere(lists, t, 0))
                lists.first_sphere_tiles.push_back(std::uint32_t(t));
        }
    lists.pixel_sphere_tests = lists.pixel_sphere_pairs;
    if (lists.pixel_sphere_pairs <= estimate_above)
        return lists;
    lists.pixel_sphere_tests = 0;
    for (int ty = 0; ty < grid.rows; ++ty)
        for (int tx = 0; tx < grid.columns; ++tx)
            lists.pixel_sphere_tests +=
                tilePixels(grid, tx, ty) *
                entriesBeforeExit(lists, grid.index(tx, ty), scene, bounds, tree, tolerance);
    return lists;
}

} // namespace rc
