#include "host/tiles/tile_cone_tree.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <numbers>

namespace rc {

namespace {

// Mean corner directions shorter than this (four unit vectors nearly cancelling) bound
// nothing useful.
constexpr double kMinimumAxisLength = 1e-9;
// A grid line whose end rays are closer than this (as the sine of their angle) spans no
// plane.
constexpr double kMinimumEdgeSine = 1e-9;
constexpr double kRightAngle = std::numbers::pi / 2;
constexpr PackedCone kUnboundedCone{0, 0, 0, -1, 0};

Vec3 viewportPoint(const Camera& c, double u, double v)
{
    return (1 - u) * ((1 - v) * c.lower_left + v * c.upper_left) +
           u * ((1 - v) * c.lower_right + v * c.upper_right);
}

std::size_t cornersOf(const TileGrid& grid)
{
    return std::size_t(grid.columns + 1) * std::size_t(grid.rows + 1);
}

// A full binary tree over n leaves has 2n - 1 nodes.
std::size_t nodesOver(std::size_t tiles)
{
    return 2 * tiles - 1;
}

} // namespace

TileConeTree::TileConeTree(const Camera& camera, const TileGrid& grid, double angular_margin)
    : camera_(camera), grid_(grid), cos_margin_(std::cos(std::min(angular_margin, kRightAngle))),
      sin_margin_(std::sin(std::min(angular_margin, kRightAngle))),
      corners_(uninitialisedArray<Vec3>(cornersOf(grid))),
      corner_row_known_(std::size_t(grid.rows + 1), false),
      nodes_(uninitialisedArray<TileConeNode>(nodesOver(grid.tileCount()))),
      column_planes_(linePlanes(grid.columns + 1, true)),
      row_planes_(linePlanes(grid.rows + 1, false))
{
    nodes_[kRoot] = nodeOver({0, 0, grid.columns, grid.rows}, kRoot + 1);
}

TileConeNode TileConeTree::nodeOver(const TileRect& r, std::uint32_t children)
{
    return {coneOver(r), r, children, false};
}

// The longer side (in tiles) cut in two, so the depth is about log2 of the tile count.
void TileConeTree::makeChildren(TileConeNode& parent)
{
    const TileRect& r = parent.rect;
    const int across = r.x1 - r.x0, up = r.y1 - r.y0;
    const bool split_x = across >= up;
    const int mid = split_x ? r.x0 + across / 2 : r.y0 + up / 2;
    const TileRect first{r.x0, r.y0, split_x ? mid : r.x1, split_x ? r.y1 : mid};
    const TileRect second{split_x ? mid : r.x0, split_x ? r.y0 : mid, r.x1, r.y1};
    const std::uint32_t c = parent.children;
    nodes_[c] = nodeOver(first, c + 2);
    nodes_[c + 1] = nodeOver(second, c + 2 * std::uint32_t(first.tiles()));
    parent.expanded = true;
}

void TileConeTree::expandAll()
{
    // Every node will be written: where none beyond the root is made yet, they are first
    // touched in order, as zeroing them at allocation would, since the expansion's scattered
    // first writes alone slow a large scene's binning (docs/performance.md, *Binning against
    // the frame*). Nodes already made by walks are left as they are.
    if (!nodes_[kRoot].expanded) {
        const std::size_t count = nodesOver(grid_.tileCount());
        std::uninitialized_default_construct_n(nodes_.get() + 1, count - 1);
    }
    expandSubtree(kRoot);
}

void TileConeTree::expandSubtree(std::uint32_t index)
{
    if (nodes_[index].isLeaf())
        return;
    const std::uint32_t c = expand(index);
    expandSubtree(c);
    expandSubtree(c + 1);
}

std::size_t TileConeTree::walkStackSize() const
{
    // halving a side of n tiles leaves at most ceil(n / 2): ceil(log2 n) halvings each way
    const auto halvings = [](int n) { return std::size_t(std::bit_width(unsigned(n - 1))); };
    return halvings(grid_.columns) + halvings(grid_.rows) + 3;
}

PackedCone TileConeTree::tileCone(std::size_t index)
{
    const int tx = int(index % std::size_t(grid_.columns));
    const int ty = int(index / std::size_t(grid_.columns));
    return coneOver({tx, ty, tx + 1, ty + 1});
}

// Where grid line bx (or by) lies on the viewport: a tile edge, clamped to the image's.
double TileConeTree::lineU(int bx) const
{
    return double(std::min(bx * grid_.tile.width, grid_.image_width)) / grid_.image_width;
}

double TileConeTree::lineV(int by) const
{
    return double(std::min(by * grid_.tile.height, grid_.image_height)) / grid_.image_height;
}

// The unit ray direction through viewport point (u, v); zero through the eye itself.
Vec3 TileConeTree::rayThrough(double u, double v) const
{
    const Vec3 d = viewportPoint(camera_, u, v) - camera_.eye;
    const double len = length(d);
    return len > 0 ? (1 / len) * d : Vec3{};
}

// Each grid line's plane through the eye and its two end rays, oriented so that the next
// line's end rays (and so every ray between them, a non-negative combination of the two)
// lie on its inner side, and likewise towards the previous line.
std::vector<TileConeTree::LinePlane> TileConeTree::linePlanes(int lines, bool columns) const
{
    const int last = columns ? grid_.rows : grid_.columns; // the other way's last line
    struct EndRays {
        Vec3 a, b;
    };
    std::vector<EndRays> ends(static_cast<std::size_t>(lines));
    std::vector<Vec3> normals(static_cast<std::size_t>(lines));
    for (int k = 0; k < lines; ++k) {
        EndRays& e = ends[std::size_t(k)];
        e = columns ? EndRays{rayThrough(lineU(k), 0), rayThrough(lineU(k), lineV(last))}
                    : EndRays{rayThrough(0, lineV(k)), rayThrough(lineU(last), lineV(k))};
        const Vec3 n = cross(e.a, e.b);
        const double len = length(n);
        normals[std::size_t(k)] = len > kMinimumEdgeSine ? (1 / len) * n : Vec3{};
    }
    // n oriented so that both of `line`'s end rays lie on its non-negative side; zero if
    // they lie on both sides
    const auto oriented = [&](Vec3 n, int line) {
        const EndRays& e = ends[std::size_t(line)];
        const double da = dot(n, e.a), db = dot(n, e.b);
        if (da >= 0 && db >= 0)
            return n;
        if (da <= 0 && db <= 0)
            return -n;
        return Vec3{};
    };
    std::vector<LinePlane> planes(static_cast<std::size_t>(lines));
    for (int k = 0; k < lines; ++k) {
        const Vec3 n = normals[std::size_t(k)];
        LinePlane& p = planes[std::size_t(k)];
        p.towards_next = k + 1 < lines ? oriented(n, k + 1) : Vec3{};
        p.towards_previous = k > 0 ? oriented(n, k - 1) : Vec3{};
    }
    return planes;
}

Vec3 TileConeTree::cornerDirection(int bx, int by)
{
    if (!corner_row_known_[std::size_t(by)])
        computeCornerRow(by);
    return corners_[std::size_t(by) * std::size_t(grid_.columns + 1) + std::size_t(bx)];
}

// A whole row at once: a walk that needs one corner of a row soon needs its neighbours,
// and a check per row costs less than one per corner.
void TileConeTree::computeCornerRow(int by)
{
    const int nx = grid_.columns + 1;
    const double v = lineV(by);
    Vec3* const row = &corners_[std::size_t(by) * std::size_t(nx)];
    for (int bx = 0; bx < nx; ++bx)
        row[bx] = rayThrough(lineU(bx), v);
    corner_row_known_[std::size_t(by)] = true;
}

PackedCone TileConeTree::coneOver(const TileRect& r)
{
    const Vec3 corners[] = {cornerDirection(r.x0, r.y0), cornerDirection(r.x1, r.y0),
                            cornerDirection(r.x0, r.y1), cornerDirection(r.x1, r.y1)};
    Vec3 sum;
    for (const Vec3& c : corners) {
        if (dot(c, c) == 0) // a corner ray through the eye itself
            return kUnboundedCone;
        sum = sum + c;
    }
    const double sum_length = length(sum);
    if (sum_length < kMinimumAxisLength)
        return kUnboundedCone;
    const Vec3 axis = (1 / sum_length) * sum;
    double min_cos = 1;
    for (const Vec3& c : corners)
        min_cos = std::min(min_cos, dot(axis, c));
    // widen by the margin: cos and sin of (half-angle + margin), without trigonometry
    const double cos_half = std::clamp(min_cos, -1.0, 1.0);
    const double sin_half = std::sqrt(1 - cos_half * cos_half);
    const double widened_cos = cos_half * cos_margin_ - sin_half * sin_margin_;
    const double widened_sin = sin_half * cos_margin_ + cos_half * sin_margin_;
    if (widened_cos <= 0) // 90 degrees or more: not a convex cone
        return kUnboundedCone;
    return {axis.x, axis.y, axis.z, widened_cos, widened_sin};
}

} // namespace rc
