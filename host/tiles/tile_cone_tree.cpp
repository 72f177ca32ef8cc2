#include "host/tiles/tile_cone_tree.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc {

namespace {

// Mean corner directions shorter than this (four unit vectors nearly cancelling) bound
// nothing useful.
constexpr double kMinimumAxisLength = 1e-9;
constexpr double kRightAngle = std::numbers::pi / 2;

Vec3 viewportPoint(const Camera& c, double u, double v)
{
    return (1 - u) * ((1 - v) * c.lower_left + v * c.upper_left) +
           u * ((1 - v) * c.lower_right + v * c.upper_right);
}

} // namespace

TileConeTree::TileConeTree(const Camera& camera, const TileGrid& grid, double angular_margin)
    : grid_(grid), cos_margin_(std::cos(std::min(angular_margin, kRightAngle))),
      sin_margin_(std::sin(std::min(angular_margin, kRightAngle)))
{
    const int nx = grid.columns + 1, ny = grid.rows + 1;
    corners_.resize(std::size_t(nx) * ny);
    for (int by = 0; by < ny; ++by)
        for (int bx = 0; bx < nx; ++bx) {
            const double u =
                double(std::min(bx * grid.tile.width, grid.image_width)) / grid.image_width;
            const double v =
                double(std::min(by * grid.tile.height, grid.image_height)) / grid.image_height;
            const Vec3 d = viewportPoint(camera, u, v) - camera.eye;
            const double len = length(d);
            corners_[std::size_t(by) * nx + bx] = len > 0 ? (1 / len) * d : Vec3{};
        }
    nodes_.reserve(2 * grid.tileCount());
    nodes_.push_back(nodeOver(0, 0, grid.columns, grid.rows));
    split(0);
    packed_.reserve(nodes_.size());
    leaf_of_tile_.resize(grid.tileCount());
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
        packed_.push_back(pack(nodes_[k]));
        if (packed_.back().tile >= 0)
            leaf_of_tile_[std::size_t(packed_.back().tile)] = k;
    }
}

Vec3 TileConeTree::cornerDirection(int bx, int by) const
{
    return corners_[std::size_t(by) * (grid_.columns + 1) + bx];
}

ViewCone TileConeTree::coneOver(int x0, int y0, int x1, int y1) const
{
    const Vec3 corners[] = {cornerDirection(x0, y0), cornerDirection(x1, y0),
                            cornerDirection(x0, y1), cornerDirection(x1, y1)};
    ViewCone cone;
    Vec3 sum;
    for (const Vec3& c : corners) {
        if (dot(c, c) == 0) { // a corner ray through the eye itself
            cone.unbounded = true;
            return cone;
        }
        sum = sum + c;
    }
    const double sum_length = length(sum);
    if (sum_length < kMinimumAxisLength) {
        cone.unbounded = true;
        return cone;
    }
    cone.axis = (1 / sum_length) * sum;
    double min_cos = 1;
    for (const Vec3& c : corners)
        min_cos = std::min(min_cos, dot(cone.axis, c));
    // widen by the margin: cos and sin of (half-angle + margin), without trigonometry
    const double cos_half = std::clamp(min_cos, -1.0, 1.0);
    const double sin_half = std::sqrt(1 - cos_half * cos_half);
    cone.cos_half = cos_half * cos_margin_ - sin_half * sin_margin_;
    cone.sin_half = sin_half * cos_margin_ + cos_half * sin_margin_;
    if (cone.cos_half <= 0) // 90 degrees or more: not a convex cone
        cone.unbounded = true;
    return cone;
}

PackedCone TileConeTree::pack(const TileConeNode& n) const
{
    const int tile = n.isLeaf() ? int(grid_.index(n.tile_x0, n.tile_y0)) : -1;
    if (n.cone.unbounded)
        return {0, 0, 0, -1, 0, n.first_child, tile};
    const ViewCone& c = n.cone;
    return {c.axis.x, c.axis.y, c.axis.z, c.cos_half, c.sin_half, n.first_child, tile};
}

TileConeNode TileConeTree::nodeOver(int x0, int y0, int x1, int y1) const
{
    return {coneOver(x0, y0, x1, y1), x0, y0, x1, y1, -1};
}

// Splits the longer side (in tiles) in half until single tiles remain. Depth is about
// log2 of the tile count.
void TileConeTree::split(int index)
{
    const TileConeNode n = nodes_[index];
    const int across = n.tile_x1 - n.tile_x0, up = n.tile_y1 - n.tile_y0;
    if (across == 1 && up == 1)
        return;
    const int first = int(nodes_.size());
    if (across >= up) {
        const int mid = n.tile_x0 + across / 2;
        nodes_.push_back(nodeOver(n.tile_x0, n.tile_y0, mid, n.tile_y1));
        nodes_.push_back(nodeOver(mid, n.tile_y0, n.tile_x1, n.tile_y1));
    } else {
        const int mid = n.tile_y0 + up / 2;
        nodes_.push_back(nodeOver(n.tile_x0, n.tile_y0, n.tile_x1, mid));
        nodes_.push_back(nodeOver(n.tile_x0, mid, n.tile_x1, n.tile_y1));
    }
    nodes_[index].first_child = first;
    split(first);
    split(first + 1);
}

} // namespace rc
