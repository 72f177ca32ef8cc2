#include "host/accel/bvh.h"

#include "host/scene/float_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rc {

namespace {

constexpr int kBins = 16;
// SAH costs, relative: a box test against a sphere test (about the same arithmetic).
constexpr double kTraversalCost = 1.0;
constexpr double kSphereCost = 1.0;

struct Box {
    Vec3 lo{INFINITY, INFINITY, INFINITY};
    Vec3 hi{-INFINITY, -INFINITY, -INFINITY};

    void grow(Vec3 p)
    {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    void grow(const Box& b)
    {
        grow(b.lo);
        grow(b.hi);
    }
    bool empty() const { return !(lo.x <= hi.x); }
    double area() const
    {
        if (empty())
            return 0;
        const Vec3 d = hi - lo;
        return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
    }
};

double axisOf(Vec3 v, int axis)
{
    return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

Box boundsOf(const Sphere& s)
{
    Box b;
    const Vec3 r{s.radius, s.radius, s.radius};
    b.grow(s.center - r);
    b.grow(s.center + r);
    return b;
}

rc_bvh_node deviceNode(const Box& b)
{
    rc_bvh_node n{};
    n.lo[0] = floatBelow(b.lo.x);
    n.lo[1] = floatBelow(b.lo.y);
    n.lo[2] = floatBelow(b.lo.z);
    n.hi[0] = floatAbove(b.hi.x);
    n.hi[1] = floatAbove(b.hi.y);
    n.hi[2] = floatAbove(b.hi.z);
    return n;
}

class Builder {
public:
    explicit Builder(const std::vector<Sphere>& spheres) : spheres_(spheres)
    {
        bvh_.spheres.resize(spheres.size());
        for (std::size_t k = 0; k < spheres.size(); ++k) {
            bvh_.spheres[k] = std::uint32_t(k);
            boxes_.push_back(boundsOf(spheres[k]));
            centroids_.push_back(spheres[k].center);
        }
        bvh_.nodes.reserve(2 * std::max<std::size_t>(spheres.size(), 1));
    }

    Bvh build()
    {
        if (!spheres_.empty())
            node(0, spheres_.size(), 1);
        return std::move(bvh_);
    }

private:
    struct Split {
        int axis = -1;
        double position = 0;
        double cost = INFINITY;
    };

    // The node over bvh_.spheres[begin, end), at `depth`; returns its index.
    std::size_t node(std::size_t begin, std::size_t end, unsigned depth)
    {
        bvh_.depth = std::max(bvh_.depth, depth);
        Box box, centroids;
        for (std::size_t i = begin; i < end; ++i) {
            box.grow(boxes_[bvh_.spheres[i]]);
            centroids.grow(centroids_[bvh_.spheres[i]]);
        }
        const std::size_t index = bvh_.nodes.size();
        bvh_.nodes.push_back(deviceNode(box));
        const std::size_t count = end - begin;
        const std::size_t middle = splitPoint(begin, end, box, centroids, depth);
        if (middle == begin || middle == end) { // a leaf
            bvh_.nodes[index].first = std::uint32_t(begin);
            bvh_.nodes[index].count = std::uint32_t(count);
            return index;
        }
        node(begin, middle, depth + 1);
        const std::size_t right = node(middle, end, depth + 1);
        bvh_.nodes[index].first = std::uint32_t(right);
        bvh_.nodes[index].count = 0;
        return index;
    }

    // Where [begin, end) splits (after partitioning it there), or begin for a leaf: the
    // SAH's plane where it beats a leaf (or the spheres are too many for one), else the
    // median where they are too many.
    std::size_t splitPoint(std::size_t begin, std::size_t end, const Box& box, const Box& centroids,
                           unsigned depth)
    {
        const std::size_t count = end - begin;
        if (count <= 1)
            return begin;
        const bool may_be_leaf = count <= kMaxLeafSpheres;
        if (depth < kSahDepth) {
            const Split sah = bestSahSplit(begin, end, centroids);
            if (sah.axis >= 0) {
                const double split_cost = kTraversalCost + sah.cost / box.area();
                if (may_be_leaf && split_cost >= kSphereCost * double(count))
                    return begin;
                const auto first = bvh_.spheres.begin();
                const auto middle =
                    std::partition(first + long(begin), first + long(end), [&](std::uint32_t k) {
                        return axisOf(centroids_[k], sah.axis) < sah.position;
                    });
                const std::size_t m = std::size_t(middle - first);
                if (m != begin && m != end)
                    return m;
            }
        }
        return may_be_leaf ? begin : medianSplit(begin, end, centroids);
    }

    // Half the spheres each side along the centroids' longest axis (index order where they
    // all coincide): what keeps the depth logarithmic.
    std::size_t medianSplit(std::size_t begin, std::size_t end, const Box& centroids)
    {
        const Vec3 extent = centroids.hi - centroids.lo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                         : extent.y >= extent.z                       ? 1
                                                                      : 2;
        const std::size_t middle = begin + (end - begin) / 2;
        std::nth_element(bvh_.spheres.begin() + long(begin), bvh_.spheres.begin() + long(middle),
                         bvh_.spheres.begin() + long(end), [&](std::uint32_t a, std::uint32_t b) {
                             const double ca = axisOf(centroids_[a], axis);
                             const double cb = axisOf(centroids_[b], axis);
                             return ca < cb || (ca == cb && a < b);
                         });
        return middle;
    }

    // The binned SAH's best plane over the centroids' extent (no axis where it is flat).
    Split bestSahSplit(std::size_t begin, std::size_t end, const Box& centroids) const
    {
        Split best;
        for (int axis = 0; axis < 3; ++axis) {
            const double lo = axisOf(centroids.lo, axis), hi = axisOf(centroids.hi, axis);
            if (!(hi > lo))
                continue;
            std::array<Box, kBins> bins{};
            std::array<std::size_t, kBins> counts{};
            const double scale = kBins / (hi - lo);
            for (std::size_t i = begin; i < end; ++i) {
                const std::uint32_t k = bvh_.spheres[i];
                const int b = std::min(kBins - 1, int((axisOf(centroids_[k], axis) - lo) * scale));
                bins[b].grow(boxes_[k]);
                ++counts[b];
            }
            // the area x count of each side for the plane after bin b
            std::array<double, kBins> left_cost{};
            Box left;
            std::size_t left_count = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                left.grow(bins[b]);
                left_count += counts[b];
                left_cost[b] = left.area() * double(left_count);
            }
            Box right;
            std::size_t right_count = 0;
            for (int b = kBins - 1; b > 0; --b) {
                right.grow(bins[b]);
                right_count += counts[b];
                const double cost =
                    kSphereCost * (left_cost[b - 1] + right.area() * double(right_count));
                if (cost < best.cost && right_count > 0 && right_count < end - begin) {
                    best.cost = cost;
                    best.axis = axis;
                    best.position = lo + double(b) / scale;
                }
            }
        }
        return best;
    }

    const std::vector<Sphere>& spheres_;
    std::vector<Box> boxes_;
    std::vector<Vec3> centroids_;
    Bvh bvh_;
};

} // namespace

Bvh buildBvh(const std::vector<Sphere>& spheres)
{
    return Builder(spheres).build();
}

std::size_t bvhBytesFor(std::size_t sphere_count)
{
    const std::size_t nodes = 2 * std::max<std::size_t>(sphere_count, 1) - 1;
    return nodes * sizeof(rc_bvh_node) + sphere_count * sizeof(std::uint32_t);
}

} // namespace rc
