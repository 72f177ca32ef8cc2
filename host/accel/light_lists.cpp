#include "host/accel/light_lists.h"

#include "host/errors.h"
#include "host/scene/float_bounds.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>

namespace rc {

namespace {

// Room for the kernel's float rounding, far beyond it (a few roundings of |p| and |L| at
// 6e-8 each): each sphere's radius widened by kRadiusSlack of |c - L| + r, each cell's cone
// by kCellSlack radians (a cell of 256 a side spans about 0.008), and each sphere's nearest
// distance lowered by kRadiusSlack of |c - L| + r.
constexpr double kRadiusSlack = 1e-4;
constexpr double kCellSlack = 1e-4;

// The kernel's positions are the scene's rounded to float, each coordinate within 2^-24 of
// its size: a sphere's distance from the light moves by at most 2^-24 (|c| + |L|), counted
// four times over. The kernel takes an entry's nearest distance as a bound on the float
// positions' distance (light_list_occluded's light_end_reach).
constexpr double kPositionRounding = 0x1p-22;

// The direction of point (s, t) of face `face` (2 axis + 1 where negative): the major
// component +-1, the other two s and t in the kernel's order (light_cell: x's face takes
// y, z; y's x, z; z's x, y).
Vec3 faceDirection(int face, double s, double t)
{
    const double sign = face % 2 ? -1.0 : 1.0;
    switch (face / 2) {
    case 0:
        return {sign, s, t};
    case 1:
        return {s, sign, t};
    default:
        return {s, t, sign};
    }
}

// A cone by its axis and the cosine and sine of its half-angle (0 to pi).
struct Cone {
    Vec3 axis;
    double cos_half = 1, sin_half = 0;
};

// The cone of half-angle acos(cos_half) + `widen` (both under pi / 2), without acos.
Cone widenedCone(Vec3 axis, double cos_half, double widen)
{
    const double sin_half = std::sqrt(std::max(0.0, 1 - cos_half * cos_half));
    const double c = std::cos(widen), s = std::sin(widen);
    return {axis, cos_half * c - sin_half * s, sin_half * c + cos_half * s};
}

// Whether two cones share a direction: the angle between their axes is at most the sum of
// their half-angles alpha + beta, as cosines: cos(alpha + beta) where the sum is under pi,
// and always where it is not (alpha >= pi - beta, cos alpha <= -cos beta).
bool overlap(const Cone& a, const Cone& b)
{
    if (a.cos_half + b.cos_half <= 0)
        return true;
    return dot(a.axis, b.axis) >= a.cos_half * b.cos_half - a.sin_half * b.sin_half;
}

// Each face's quadtree of cell blocks, level by level (level L has 4^L blocks, row-major),
// each block's cone bounding its directions: the cone about its centre's direction out to
// its farthest corner (a convex spherical quadrilateral is farthest from a point inside at a
// corner), widened by kCellSlack.
class FaceTrees {
public:
    explicit FaceTrees(int cells_per_side) : levels_(std::countr_zero(unsigned(cells_per_side)))
    {
        for (int face = 0; face < kCubeFaces; ++face)
            for (int level = 0; level <= levels_; ++level) {
                const int side = 1 << level;
                const double size = 2.0 / side;
                for (int y = 0; y < side; ++y)
                    for (int x = 0; x < side; ++x)
                        cones_.push_back(blockCone(face, -1 + x * size, -1 + y * size, size));
            }
    }

    int levels() const { return levels_; }

    const Cone& cone(int face, int level, int x, int y) const
    {
        const std::size_t per_face = ((std::size_t(1) << 2 * (levels_ + 1)) - 1) / 3;
        const std::size_t before = ((std::size_t(1) << 2 * level) - 1) / 3;
        return cones_[face * per_face + before + (std::size_t(y) << level) + x];
    }

private:
    static Cone blockCone(int face, double s0, double t0, double size)
    {
        const Vec3 centre = normalize(faceDirection(face, s0 + size / 2, t0 + size / 2));
        double cos_farthest = 1;
        for (double s : {s0, s0 + size})
            for (double t : {t0, t0 + size})
                cos_farthest =
                    std::min(cos_farthest, dot(centre, normalize(faceDirection(face, s, t))));
        return widenedCone(centre, std::clamp(cos_farthest, -1.0, 1.0), kCellSlack);
    }

    int levels_;
    std::vector<Cone> cones_;
};

struct CellEntry {
    std::uint32_t cell;
    rc_tile_entry entry;
};

// The cells of one face whose cones meet `sphere`'s, below block (level, x, y).
void coverFace(const FaceTrees& trees, const Cone& sphere, int face, int level, int x, int y,
               int cells_per_side, rc_tile_entry entry, std::vector<CellEntry>& out)
{
    if (!overlap(sphere, trees.cone(face, level, x, y)))
        return;
    if (level == trees.levels()) {
        const auto cell = std::uint32_t((face * cells_per_side + y) * cells_per_side + x);
        out.push_back({cell, entry});
        return;
    }
    for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx)
            coverFace(trees, sphere, face, level + 1, 2 * x + dx, 2 * y + dy, cells_per_side, entry,
                      out);
}

// One light's entries, cell by cell; false where they would pass `budget`.
bool lightEntries(const Scene& scene, Vec3 light, const FaceTrees& trees, int cells_per_side,
                  std::size_t budget, std::vector<CellEntry>& out)
{
    for (std::size_t k = 0; k < scene.spheres.size(); ++k) {
        const Sphere& s = scene.spheres[k];
        const Vec3 to_centre = s.center - light;
        const double d = length(to_centre);
        const double slack = kRadiusSlack * (d + s.radius);
        const double r = s.radius + slack;
        // its silhouette's cone, sin = r / d; around the light (or at it): every direction
        const Cone cone = d > r ? Cone{(1 / d) * to_centre, std::sqrt((d - r) * (d + r)) / d, r / d}
                                : Cone{{0, 0, 1}, -1, 0};
        const double moved = kPositionRounding * (length(s.center) + length(light));
        const rc_tile_entry entry{std::uint32_t(k),
                                  floatBelow(std::max(0.0, d - r - slack - moved))};
        for (int face = 0; face < kCubeFaces; ++face)
            coverFace(trees, cone, face, 0, 0, 0, cells_per_side, entry, out);
        if (out.size() > budget)
            return false;
    }
    return true;
}

// The cell entries of one light, cell by cell, at the finest resolution from `finest` down
// whose entries stay within `room`; empty, with 0 cells a side, where none does.
int lightEntriesWithin(const Scene& scene, Vec3 light, int finest, std::size_t room,
                       std::map<int, FaceTrees>& trees, std::vector<CellEntry>& found)
{
    for (int n = finest; n >= kFewestLightCells; n /= 2) {
        found.clear();
        const std::size_t budget = std::min(
            room, lightCellsPerLight(n) + kMostLightEntriesPerSphere * scene.spheres.size());
        const FaceTrees& t = trees.try_emplace(n, n).first->second;
        if (lightEntries(scene, light, t, n, budget, found))
            return n;
    }
    found.clear();
    return 0;
}

void sortByCellThenDistance(std::vector<CellEntry>& found)
{
    std::sort(found.begin(), found.end(), [](const CellEntry& a, const CellEntry& b) {
        if (a.cell != b.cell)
            return a.cell < b.cell;
        if (a.entry.nearest_t != b.entry.nearest_t)
            return a.entry.nearest_t < b.entry.nearest_t;
        return a.entry.sphere < b.entry.sphere;
    });
}

} // namespace

std::size_t lightCellsPerLight(int cells_per_side)
{
    return std::size_t(kCubeFaces) * std::size_t(cells_per_side) * std::size_t(cells_per_side);
}

int finestLightCells(std::size_t spheres)
{
    const auto root = unsigned(std::ceil(std::sqrt(double(spheres))));
    return std::clamp(int(std::bit_ceil(std::max(root, 1u))), kFewestLightCells, kMostLightCells);
}

LightLists buildLightLists(const Scene& scene, std::size_t max_entry_bytes, int finest)
{
    if (finest == 0)
        finest = finestLightCells(scene.spheres.size());
    if (finest < kFewestLightCells || !std::has_single_bit(unsigned(finest)))
        throw UsageError("light cells per side " + std::to_string(finest) +
                         ": allowed, a power of two from " + std::to_string(kFewestLightCells));
    const auto points = lightsOf<PointLight>(scene);
    LightLists lists;
    lists.offsets.resize(kLightHeaderWords * points.size());
    std::map<int, FaceTrees> trees;
    std::vector<CellEntry> found;
    const std::size_t most_entries = max_entry_bytes / sizeof(rc_tile_entry);
    for (std::size_t p = 0; p < points.size(); ++p) {
        const std::size_t room = most_entries - std::min(most_entries, lists.entries.size());
        const int n = points[p].shadows ? lightEntriesWithin(scene, points[p].position, finest,
                                                             room, trees, found)
                                        : 0;
        lists.offsets[kLightHeaderWords * p] = std::uint32_t(n);
        lists.offsets[kLightHeaderWords * p + 1] = std::uint32_t(lists.offsets.size());
        if (n == 0)
            continue;
        sortByCellThenDistance(found);
        std::size_t next = 0;
        for (std::size_t c = 0; c < lightCellsPerLight(n); ++c) {
            lists.offsets.push_back(std::uint32_t(lists.entries.size()));
            for (; next < found.size() && found[next].cell == c; ++next)
                lists.entries.push_back(found[next].entry);
        }
        lists.offsets.push_back(std::uint32_t(lists.entries.size()));
    }
    return lists;
}

} // namespace rc
