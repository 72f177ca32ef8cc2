// Bounding cones of the camera's rays over rectangles of screen tiles, as a binary tree
// whose leaves are single tiles.
//
// Why a cone is enough for any viewport: over a rectangle [u0,u1] x [v0,v1] the bilinear
// viewport P(u,v) (formula 4) is itself bilinear, so every point of it is a convex
// combination of its four corners, and every ray direction P - e a non-negative
// combination of the four corner directions. A circular cone about the mean corner
// direction whose half-angle reaches every corner contains them all while the half-angle
// stays below 90 degrees (such a cone is convex). Rectangles are bounded by pixel edges,
// not centres, so the cone holds every pixel centre's ray with room to spare.
#pragma once

#include "host/scene/scene.h"
#include "host/scene/vec3.h"
#include "host/tiles/tile_grid.h"

#include <vector>

namespace rc {

struct ViewCone {
    Vec3 axis;           // unit
    double cos_half = 1; // of the half-angle, margin included
    double sin_half = 0;
    bool unbounded = false; // no convex cone holds these rays: everything may be seen
};

struct TileConeNode {
    ViewCone cone;
    int tile_x0 = 0, tile_y0 = 0, tile_x1 = 0, tile_y1 = 0; // tiles [x0, x1) x [y0, y1)
    int first_child = -1; // children are first_child and first_child + 1; -1 for a leaf

    bool isLeaf() const { return first_child < 0; }
};

// What the traversal reads of a node, packed small (48 bytes) for the cache. An unbounded
// cone is stored as one every sphere passes: axis 0, cos_half -1, sin_half 0.
struct PackedCone {
    double axis_x, axis_y, axis_z, cos_half, sin_half;
    int first_child; // -1 for a leaf
    int tile;        // a leaf's tile index (row-major), else -1
};

class TileConeTree {
public:
    // `angular_margin` (radians) widens every cone, for the kernel's own rounding of its
    // rays.
    TileConeTree(const Camera& camera, const TileGrid& grid, double angular_margin);

    const std::vector<PackedCone>& packed() const { return packed_; }
    // The leaf cone of tile `index` (row-major).
    const PackedCone& tileCone(std::size_t index) const { return packed_[leaf_of_tile_[index]]; }

private:
    TileConeNode nodeOver(int x0, int y0, int x1, int y1) const;
    PackedCone pack(const TileConeNode& n) const;
    void split(int index);
    ViewCone coneOver(int x0, int y0, int x1, int y1) const;
    Vec3 cornerDirection(int boundary_x, int boundary_y) const;

    TileGrid grid_;
    double cos_margin_, sin_margin_; // of the angular margin
    std::vector<Vec3> corners_;      // unit ray directions at tile-edge grid points
    std::vector<TileConeNode> nodes_;
    std::vector<PackedCone> packed_;
    std::vector<std::size_t> leaf_of_tile_;
};

} // namespace rc
