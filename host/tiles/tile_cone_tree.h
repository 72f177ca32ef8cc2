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
//
// A node halves its rectangle's longer side. The tree grows as walks reach it: a node's
// two children are made (rectangles and cones) the first time a walk expands it, so a
// scene whose spheres all lie in a few tiles (the depth stack) makes a few dozen nodes,
// not two per tile of the grid. The ray directions at the tiles' corners are likewise
// computed a row at a time, when a cone first needs one. Where each node lives is fixed
// by the grid alone: its two children side by side, so a walk finds both cones in
// neighbouring memory, then the first child's descendants (2n - 2 nodes over its n
// tiles), then the second's.
//
// A leaf is also bounded by its tile's four edge planes through the eye: over a bilinear
// viewport a grid line (constant u or v) is straight, so the rays along it lie in one
// plane, and every ray of the tile lies on the side of its edge's plane where the
// neighbouring grid line's rays lie. That is a far tighter bound than the circle around
// a sliver of a tile (an image much wider than its viewport). The planes are per grid
// line, all made with the tree: a few hundred, not four per tile.
#pragma once

#include "host/scene/scene.h"
#include "host/scene/vec3.h"
#include "host/tiles/tile_grid.h"
#include "host/tiles/uninitialised_array.h"

#include <cstdint>
#include <vector>

namespace rc {

// Tiles [x0, x1) x [y0, y1).
struct TileRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    int tiles() const { return (x1 - x0) * (y1 - y0); }
    bool isSingleTile() const { return x1 - x0 == 1 && y1 - y0 == 1; }
};

// What a walk tests of a node. An unbounded cone, one that no convex cone holds
// (everything may be seen), is one every sphere passes: axis 0, cos_half -1, sin_half 0.
struct PackedCone {
    double axis_x, axis_y, axis_z; // unit, or 0 where unbounded
    double cos_half, sin_half;     // of the half-angle, margin included

    bool isUnbounded() const { return cos_half < 0; }
};

// A tile's edge planes through the eye, as unit normals pointing into the tile: left,
// right, bottom, top. A zero normal bounds nothing (no plane there: a grid line whose end
// rays are too close to span one, or whose neighbour's rays lie on both of its sides, as
// on a viewport twisted past the eye).
struct TileFaces {
    Vec3 inward[4];
};

// A node: 64 bytes, one cache line.
struct TileConeNode {
    PackedCone cone;
    TileRect rect;
    std::uint32_t children; // where its two children are (or will be made)
    bool expanded;          // whether they have been

    bool isLeaf() const { return rect.isSingleTile(); }
};

class TileConeTree {
public:
    static constexpr std::uint32_t kRoot = 0;

    // `angular_margin` (radians) widens every cone, for the kernel's own rounding of its
    // rays. Computes the root's cone.
    TileConeTree(const Camera& camera, const TileGrid& grid, double angular_margin);

    const TileConeNode& node(std::uint32_t index) const { return nodes_[index]; }

    // The index of node `index`'s first child (the second is the next), making both on
    // first use. Not safe to call from several threads at once, unless expandAll() has
    // run (every node is then only read).
    std::uint32_t expand(std::uint32_t index)
    {
        TileConeNode& n = nodes_[index];
        if (!n.expanded)
            makeChildren(n);
        return n.children;
    }
    void expandAll();

    // More levels than a depth-first walk goes down, with two to spare: a walk that keeps
    // a buffer (or a waiting sibling) per level below the root fits in this many.
    std::size_t walkStackSize() const;

    // The cone of a single tile (row-major index), computed as its leaf's would be.
    PackedCone tileCone(std::size_t index);
    // Tile (tx, ty)'s edge planes. Read-only: safe from any thread.
    TileFaces faces(int tx, int ty) const
    {
        return {{column_planes_[std::size_t(tx)].towards_next,
                 column_planes_[std::size_t(tx) + 1].towards_previous,
                 row_planes_[std::size_t(ty)].towards_next,
                 row_planes_[std::size_t(ty) + 1].towards_previous}};
    }
    // The sine of the angular margin: how far, as a share of the distance, the kernel's
    // rays may stray outside a tile's planes.
    double sinMargin() const { return sin_margin_; }
    const TileGrid& grid() const { return grid_; }

private:
    // The plane through the eye and one grid line, oriented towards each neighbouring
    // line (zero where it bounds nothing on that side, or there is no such line).
    struct LinePlane {
        Vec3 towards_next, towards_previous;
    };
    std::vector<LinePlane> linePlanes(int lines, bool columns) const;
    double lineU(int boundary_x) const;
    double lineV(int boundary_y) const;
    Vec3 rayThrough(double u, double v) const;
    void makeChildren(TileConeNode& parent);
    void expandSubtree(std::uint32_t index);
    TileConeNode nodeOver(const TileRect& r, std::uint32_t children);
    PackedCone coneOver(const TileRect& r);
    Vec3 cornerDirection(int boundary_x, int boundary_y);
    void computeCornerRow(int boundary_y);

    Camera camera_;
    TileGrid grid_;
    double cos_margin_, sin_margin_; // of the angular margin
    // Unit ray directions at tile-edge grid points, a row computed on first use.
    UninitialisedArray<Vec3> corners_;
    std::vector<bool> corner_row_known_;
    // Room for every node, left uninitialised (its pages untouched) until made.
    UninitialisedArray<TileConeNode> nodes_;
    // Indexed by grid line: columns + 1 and rows + 1 of them.
    std::vector<LinePlane> column_planes_, row_planes_;
};

} // namespace rc
