#include "host/tiles/tile_binning.h"

#include "host/errors.h"
#include "host/scene/float_bounds.h"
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
    b.nearest_t = floatBelow(d - r - tol.depth_relative * (d + s.radius));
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

// Each tile's list, nearest possible hit first, ties by index, for the kernel's early exit:
// a total order, so the lists do not depend on the order the walk found their entries in.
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

BinningTolerance BinningTolerance::wellConditionedFloat()
{
    BinningTolerance t;
    t.relative = kPositionRoundings * kFloatUnitRoundoff;
    t.depth_relative = kDepthRoundings * kFloatUnitRoundoff;
    return t;
}

BinningTolerance BinningTolerance::textbookFloat()
{
    BinningTolerance t = wellConditionedFloat();
    t.depth_relative = kFastDepthRelative;
    t.cancelling_roots = true;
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
// add per sphere makes the workers fight over its cache line (docs/performance.md, *Binning
// against the frame*). A worker stops within about this many entries of passing the limit.
constexpr std::size_t kEntriesPerSharedCount = 1 << 16;

// Finds the tiles of many spheres at once, depth first down the cone tree: each node
// takes the spheres that passed its parent and hands on to each child those that pass
// the child's cone, and a leaf keeps those that pass its edge planes as well. A sphere at
// a time would walk the same nodes with a branch and a dependent load per test
// (docs/experiments.md); a node's spheres in a row are a short loop without either. Adds to
// `total` as it goes and stops once `total` passes `max_entries` (the caller then refuses
// the scene).
class BatchWalk {
public:
    BatchWalk(TileConeTree& tree, const std::vector<SphereBound>& bounds, std::size_t max_entries,
              std::atomic<std::size_t>& total, std::vector<TouchedTile>& out)
        : tree_(tree), bounds_(bounds), max_entries_(max_entries), total_(total), out_(out),
          scratch_(tree.walkStackSize())
    {
    }

    // An `everywhere` sphere: one entry that stands for every tile.
    void addEverywhere(std::uint32_t sphere)
    {
        out_.push_back({kEveryTile, sphere});
        count(tree_.grid().tileCount());
    }

    // Spheres that passed node `index`'s cone (in `spheres`, ascending).
    void walk(std::uint32_t index, std::size_t depth, const std::uint32_t* spheres, std::size_t n)
    {
        if (over_)
            return;
        const TileConeNode& node = tree_.node(index);
        if (node.isLeaf()) {
            keepFacing(node, spheres, n);
            return;
        }
        const std::uint32_t first = tree_.expand(index);
        std::vector<std::uint32_t>& passed = scratch_[depth];
        passed.resize(std::max(passed.size(), n));
        for (std::uint32_t child = first; child != first + 2; ++child) {
            const std::size_t m = passing(tree_.node(child).cone, spheres, n, passed.data());
            if (m)
                walk(child, depth + 1, passed.data(), m);
        }
    }

    // Adds what is still pending to `total`.
    void finish() { flush(); }

private:
    std::size_t passing(const PackedCone& cone, const std::uint32_t* spheres, std::size_t n,
                        std::uint32_t* passed) const
    {
        std::size_t m = 0;
        for (std::size_t i = 0; i < n; ++i) {
            passed[m] = spheres[i]; // kept only if it passes
            m += mayTouch(cone, bounds_[spheres[i]]);
        }
        return m;
    }

    void keepFacing(const TileConeNode& leaf, const std::uint32_t* spheres, std::size_t n)
    {
        const TileFaces faces = tree_.faces(leaf.rect.x0, leaf.rect.y0);
        const auto tile = std::uint32_t(tree_.grid().index(leaf.rect.x0, leaf.rect.y0));
        std::size_t kept = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (mayTouchFaces(faces, bounds_[spheres[i]], tree_.sinMargin())) {
                out_.push_back({tile, spheres[i]});
                ++kept;
            }
        count(kept);
    }

    void count(std::size_t entries)
    {
        pending_ += entries;
        if (pending_ >= kEntriesPerSharedCount)
            flush();
    }

    void flush()
    {
        if (total_.fetch_add(pending_) + pending_ > max_entries_)
            over_ = true;
        pending_ = 0;
    }

    TileConeTree& tree_;
    const std::vector<SphereBound>& bounds_;
    std::size_t max_entries_;
    std::atomic<std::size_t>& total_;
    std::vector<TouchedTile>& out_;
    // The spheres passing a child, one buffer per depth, reused across siblings.
    std::vector<std::vector<std::uint32_t>> scratch_;
    std::size_t pending_ = 0; // entries not yet in `total_`
    bool over_ = false;
};

// The tiles of spheres [begin, end).
std::vector<TouchedTile> touchedTiles(TileConeTree& tree, const std::vector<SphereBound>& bounds,
                                      std::uint32_t begin, std::uint32_t end,
                                      std::size_t max_entries, std::atomic<std::size_t>& total)
{
    std::vector<TouchedTile> out;
    BatchWalk walk(tree, bounds, max_entries, total, out);
    const PackedCone& root = tree.node(TileConeTree::kRoot).cone;
    std::vector<std::uint32_t> in_view;
    for (std::uint32_t k = begin; k != end; ++k) {
        if (bounds[k].everywhere)
            walk.addEverywhere(k);
        else if (mayTouch(root, bounds[k]))
            in_view.push_back(k);
    }
    if (!in_view.empty())
        walk.walk(TileConeTree::kRoot, 0, in_view.data(), in_view.size());
    walk.finish();
    return out;
}

// Spheres [begin, end)'s bounds into `bounds`, sized for every sphere.
void boundSpheres(const Scene& scene, const BinningTolerance& tolerance, std::uint32_t begin,
                  std::uint32_t end, std::vector<SphereBound>& bounds)
{
    for (std::uint32_t k = begin; k != end; ++k)
        bounds[k] = boundOf(scene.spheres[k], scene.camera.eye, tolerance);
}

// The spheres' bounds and touched tiles, found by one worker per slice of the spheres (the
// bounds too: on one thread they are a large share of a large field's binning,
// docs/performance.md, *Binning against the frame*).
// A single worker computes only the cones its walks reach; several share every cone,
// computed before they start.
std::vector<std::vector<TouchedTile>> touchedTilesInParallel(TileConeTree& tree, const Scene& scene,
                                                             const BinningTolerance& tolerance,
                                                             std::vector<SphereBound>& bounds,
                                                             std::size_t max_entries,
                                                             std::size_t& total)
{
    const std::size_t count = scene.spheres.size();
    bounds.assign(count, SphereBound{});
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t workers = std::clamp<std::size_t>(count / kSpheresPerWorker, 1, hardware);
    std::vector<std::vector<TouchedTile>> slices(workers);
    std::atomic<std::size_t> shared_total{0};
    if (workers == 1) {
        boundSpheres(scene, tolerance, 0, std::uint32_t(count), bounds);
        slices[0] = touchedTiles(tree, bounds, 0, std::uint32_t(count), max_entries, shared_total);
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
            boundSpheres(scene, tolerance, begin, end, bounds);
            slices[w] = touchedTiles(tree, bounds, begin, end, max_entries, shared_total);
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
    std::size_t total = 0;
    const auto slices = touchedTilesInParallel(tree, scene, tolerance, bounds, max_entries, total);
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
            if (listsSphere(lists, t, std::uint32_t(scene.edited_sphere)))
                lists.edited_sphere_tiles.push_back(std::uint32_t(t));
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
