#include "host/accel/bvh.h"

#include "host/scene/float_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <thread>

namespace rc {

namespace {

constexpr int kBins = 16;
// The most spheres a node's binning reads; a larger node bins an even sample of them.
constexpr std::size_t kMostBinnedSpheres = 2048;
// SAH costs, relative: a box test against a sphere test (about the same arithmetic).
constexpr double kTraversalCost = 1.0;
constexpr double kSphereCost = 1.0;
// A subtree over fewer spheres than this stays on its parent's thread, so that a small
// scene's build starts no thread at all (the halving budget of threads already keeps the
// large ones to the tree's top splits).
constexpr std::size_t kSpheresPerThread = 8192;

constexpr float kFloatInfinity = std::numeric_limits<float>::infinity();

// A box in floats, rounded outwards from the spheres' double bounds: unions of such boxes
// are exact, so the device's nodes are these boxes as they are.
struct FloatBox {
    std::array<float, 3> lo; // no initialiser, so that arrays of items start unwritten
    std::array<float, 3> hi;

    static FloatBox empty()
    {
        return {{kFloatInfinity, kFloatInfinity, kFloatInfinity},
                {-kFloatInfinity, -kFloatInfinity, -kFloatInfinity}};
    }

    void grow(const FloatBox& b)
    {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], b.lo[a]);
            hi[a] = std::max(hi[a], b.hi[a]);
        }
    }
    double area() const
    {
        if (!(lo[0] <= hi[0]))
            return 0;
        const double dx = double(hi[0]) - lo[0], dy = double(hi[1]) - lo[1],
                     dz = double(hi[2]) - lo[2];
        return 2 * (dx * dy + dy * dz + dz * dx);
    }
};

// A sphere as the builder moves it: its box beside its index, so that every pass reads one
// array in order. Its centroid, doubled, is lo + hi: in float, and as good for binning.
struct Item {
    FloatBox box;
    std::uint32_t sphere;

    float centroid(int axis) const { return box.lo[axis] + box.hi[axis]; }
};

// Items [begin, end) of the buffer `items`, their boxes' bounds and their (doubled)
// centroids' bounds.
struct Range {
    std::size_t begin = 0, end = 0;
    Item* items = nullptr;
    FloatBox box = FloatBox::empty();
    FloatBox centroids = FloatBox::empty();

    std::size_t count() const { return end - begin; }
    void grow(const Item& item)
    {
        box.grow(item.box);
        for (int a = 0; a < 3; ++a) {
            const float c = item.centroid(a);
            centroids.lo[a] = std::min(centroids.lo[a], c);
            centroids.hi[a] = std::max(centroids.hi[a], c);
        }
    }
};

// One axis's bins over a node's centroids: binning and partitioning use this one
// arithmetic, so that a split's sides hold exactly the counts the SAH saw.
struct AxisBins {
    float lo = 0, scale = 0;
    int count = 0;

    // `count` bins for centroids in [lo, hi], or none (usable() false) where the extent is
    // flat, not finite, or too thin for its reciprocal.
    static AxisBins over(float lo, float hi, int count)
    {
        AxisBins bins{lo, hi > lo ? float(count) / (hi - lo) : 0.0f, count};
        if (!(std::isfinite(bins.scale) && std::isfinite(lo) && std::isfinite(hi)))
            bins.scale = 0;
        return bins;
    }
    bool usable() const { return scale > 0; }
    // In [0, count) for any centroid, NaN and infinities included.
    int of(float c) const
    {
        const float t = (c - lo) * scale;
        return t >= 0 ? (t < float(count - 1) ? int(t) : count - 1) : 0;
    }
};

struct Split {
    int axis = -1;
    int bin = 0; // the right side's first bin
    double cost = INFINITY;
};

Item itemOf(const Sphere& s, std::uint32_t index)
{
    Item item;
    item.box.lo = {floatBelow(s.center.x - s.radius), floatBelow(s.center.y - s.radius),
                   floatBelow(s.center.z - s.radius)};
    item.box.hi = {floatAbove(s.center.x + s.radius), floatAbove(s.center.y + s.radius),
                   floatAbove(s.center.z + s.radius)};
    item.sphere = index;
    return item;
}

// A centroid as a key that orders: NaN (a box over all of float's range) last.
float orderable(float c)
{
    return std::isnan(c) ? kFloatInfinity : c;
}

rc_bvh_node deviceNode(const FloatBox& b)
{
    rc_bvh_node n{};
    for (int a = 0; a < 3; ++a) {
        n.lo[a] = b.lo[a];
        n.hi[a] = b.hi[a];
    }
    return n;
}

class Builder {
public:
    // Items move between `items` and `scratch` (of the same size) as they are partitioned;
    // each leaf writes its spheres' indices to `order`, at the leaf's positions.
    Builder(Item* items, Item* scratch, std::uint32_t* order)
        : buffers_{items, scratch}, order_(order)
    {
    }

    // Appends the subtree over `range` at `depth` to `out`, numbered as `out` is (its
    // root at out.size()), on up to `threads` threads; returns the subtree's deepest level.
    unsigned subtree(const Range& range, unsigned depth, unsigned threads,
                     std::vector<rc_bvh_node>& out)
    {
        const std::size_t index = out.size();
        out.push_back(deviceNode(range.box));
        Range left, right;
        int axis = 0;
        if (!split(range, depth, left, right, axis)) {
            for (std::size_t i = range.begin; i < range.end; ++i)
                order_[i] = range.items[i].sphere;
            out[index].first = std::uint32_t(range.begin);
            out[index].count = static_cast<unsigned short>(range.count());
            return depth;
        }
        out[index].axis = static_cast<unsigned short>(axis);
        unsigned deepest = 0;
        if (threads > 1 && right.count() >= kSpheresPerThread) {
            // the right side into nodes of its own, renumbered as it is appended
            std::vector<rc_bvh_node> right_nodes;
            const unsigned right_threads = threads / 2;
            auto right_depth = std::async(std::launch::async, [&] {
                return subtree(right, depth + 1, right_threads, right_nodes);
            });
            deepest = subtree(left, depth + 1, threads - right_threads, out);
            deepest = std::max(deepest, right_depth.get());
            const std::size_t offset = out.size();
            for (rc_bvh_node n : right_nodes) {
                if (n.count == 0)
                    n.first += std::uint32_t(offset);
                out.push_back(n);
            }
            out[index].first = std::uint32_t(offset);
        } else {
            deepest = subtree(left, depth + 1, threads, out);
            out[index].first = std::uint32_t(out.size());
            deepest = std::max(deepest, subtree(right, depth + 1, threads, out));
        }
        out[index].count = 0;
        return deepest;
    }

private:
    // Splits `range` into `left` and `right` (partitioning its items; `left` the lower
    // along `axis`), or returns false for a leaf: the SAH's plane where it beats a leaf (or
    // the spheres are too many for one), else the median where they are too many.
    bool split(const Range& range, unsigned depth, Range& left, Range& right, int& axis)
    {
        const std::size_t count = range.count();
        if (count <= 1)
            return false;
        if (count == 2)
            return depth < kSahDepth && splitPair(range, left, right, axis);
        const bool may_be_leaf = count <= kMaxLeafSpheres;
        if (depth < kSahDepth) {
            // a bin a sphere, up to kBins: a small node's bins cost more than its spheres
            const int bins = int(std::min<std::size_t>(count, kBins));
            std::array<AxisBins, 3> axes;
            for (int a = 0; a < 3; ++a)
                axes[a] = AxisBins::over(range.centroids.lo[a], range.centroids.hi[a], bins);
            const Split sah = bestSahSplit(range, axes);
            if (sah.axis >= 0) {
                const double split_cost = kTraversalCost + sah.cost / range.box.area();
                if (may_be_leaf && split_cost >= kSphereCost * double(count))
                    return false;
                partition(range, axes[sah.axis], sah, left, right);
                axis = sah.axis;
                return true;
            }
        }
        if (may_be_leaf)
            return false;
        axis = medianSplit(range, left, right);
        return true;
    }

    // Two spheres: the SAH's only split (one each side) against a leaf of both, without
    // bins, since nearly half of a tree's inner nodes hold two. No split for spheres with
    // one centroid, as binning finds no plane between them; the axis is the one their
    // centroids lie farthest apart along.
    bool splitPair(const Range& range, Range& left, Range& right, int& axis)
    {
        Item& first = range.items[range.begin];
        Item& second = range.items[range.begin + 1];
        float apart = 0;
        for (int a = 0; a < 3; ++a) {
            const float gap = std::abs(first.centroid(a) - second.centroid(a));
            if (gap > apart) {
                apart = gap;
                axis = a;
            }
        }
        const double split_cost = kTraversalCost + kSphereCost *
                                                       (first.box.area() + second.box.area()) /
                                                       range.box.area();
        if (!(apart > 0) || split_cost >= 2 * kSphereCost)
            return false;
        if (second.centroid(axis) < first.centroid(axis))
            std::swap(first, second);
        boundSides(range, range.begin + 1, range.items, left, right);
        return true;
    }

    // The binned SAH's best plane, all three axes binned in one pass over the items.
    Split bestSahSplit(const Range& range, const std::array<AxisBins, 3>& axes) const
    {
        std::array<std::array<FloatBox, kBins>, 3> bins;
        std::array<std::array<std::size_t, kBins>, 3> counts;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < axes[a].count; ++b) {
                bins[a][b] = FloatBox::empty();
                counts[a][b] = 0;
            }
        const std::array<bool, 3> usable{axes[0].usable(), axes[1].usable(), axes[2].usable()};
        // a large node's plane from a sample of its spheres: about as good, and what it
        // saves is most of the binning
        const std::size_t step = std::max<std::size_t>(1, range.count() / kMostBinnedSpheres);
        for (std::size_t i = range.begin; i < range.end; i += step) {
            const Item& item = range.items[i];
            for (int a = 0; a < 3; ++a) {
                if (!usable[a])
                    continue;
                const int b = axes[a].of(item.centroid(a));
                bins[a][b].grow(item.box);
                ++counts[a][b];
            }
        }
        const std::size_t binned = (range.count() + step - 1) / step;
        Split best;
        for (int a = 0; a < 3; ++a)
            if (usable[a])
                bestPlaneOnAxis(bins[a], counts[a], axes[a].count, binned, a, best);
        return best;
    }

    // Improves `best` with the cheapest plane between two of one axis's bins that leaves
    // spheres on both sides: area x count of each side, swept from each end.
    static void bestPlaneOnAxis(const std::array<FloatBox, kBins>& bins,
                                const std::array<std::size_t, kBins>& counts, int bin_count,
                                std::size_t total, int axis, Split& best)
    {
        std::array<double, kBins> left_cost; // for the plane after bin b
        FloatBox left = FloatBox::empty();
        std::size_t left_count = 0;
        for (int b = 0; b < bin_count - 1; ++b) {
            left.grow(bins[b]);
            left_count += counts[b];
            left_cost[b] = left.area() * double(left_count);
        }
        FloatBox right = FloatBox::empty();
        std::size_t right_count = 0;
        for (int b = bin_count - 1; b > 0; --b) {
            right.grow(bins[b]);
            right_count += counts[b];
            const double cost =
                kSphereCost * (left_cost[b - 1] + right.area() * double(right_count));
            if (cost < best.cost && right_count > 0 && right_count < total) {
                best = Split{axis, b, cost};
            }
        }
    }

    // The items whose bin on the split's axis is before its plane first, into the other
    // buffer, then each side's bounds. Without branches (each item is written to both
    // ends, and one end moves on), since which side an item takes is a coin toss to the
    // predictor.
    void partition(const Range& range, const AxisBins& axis, const Split& split, Range& left,
                   Range& right)
    {
        Item* const to = range.items == buffers_[0] ? buffers_[1] : buffers_[0];
        std::size_t low = range.begin, high = range.end;
        for (std::size_t i = range.begin; i < range.end; ++i) {
            const Item& item = range.items[i];
            const bool goes_left = axis.of(item.centroid(split.axis)) < split.bin;
            to[low] = item;
            to[high - 1] = item;
            low += goes_left;
            high -= !goes_left;
        }
        boundSides(range, low, to, left, right);
    }

    // Half the spheres each side along the centroids' longest axis (index order where they
    // all coincide), which it returns: what keeps the depth logarithmic.
    int medianSplit(const Range& range, Range& left, Range& right)
    {
        std::array<double, 3> extent;
        for (int a = 0; a < 3; ++a)
            extent[a] = double(range.centroids.hi[a]) - range.centroids.lo[a];
        const int axis = extent[0] >= extent[1] && extent[0] >= extent[2] ? 0
                         : extent[1] >= extent[2]                         ? 1
                                                                          : 2;
        const std::size_t middle = range.begin + range.count() / 2;
        Item* const first = range.items;
        std::nth_element(first + range.begin, first + middle, first + range.end,
                         [axis](const Item& a, const Item& b) {
                             const float ca = orderable(a.centroid(axis));
                             const float cb = orderable(b.centroid(axis));
                             return ca < cb || (ca == cb && a.sphere < b.sphere);
                         });
        boundSides(range, middle, range.items, left, right);
        return axis;
    }

    // `range` split at `middle` into `left` and `right`, whose items are in `items` now,
    // with their bounds.
    static void boundSides(const Range& range, std::size_t middle, Item* items, Range& left,
                           Range& right)
    {
        left = Range{};
        right = Range{};
        left.items = right.items = items;
        left.begin = range.begin;
        left.end = right.begin = middle;
        right.end = range.end;
        for (std::size_t i = left.begin; i < left.end; ++i)
            left.grow(items[i]);
        for (std::size_t i = right.begin; i < right.end; ++i)
            right.grow(items[i]);
    }

    std::array<Item*, 2> buffers_;
    std::uint32_t* order_;
};

// The spheres as items, and their bounds, in `threads` slices at once.
Range itemsOf(const std::vector<Sphere>& spheres, Item* items, unsigned threads)
{
    const std::size_t count = spheres.size();
    const std::size_t slices = std::clamp<std::size_t>(count / kSpheresPerThread, 1, threads);
    const std::size_t per = (count + slices - 1) / slices;
    std::vector<Range> bounds(slices);
    const auto fill = [&](std::size_t slice) {
        for (std::size_t k = slice * per; k < std::min(count, (slice + 1) * per); ++k) {
            items[k] = itemOf(spheres[k], std::uint32_t(k));
            bounds[slice].grow(items[k]);
        }
    };
    std::vector<std::future<void>> others;
    for (std::size_t slice = 1; slice < slices; ++slice)
        others.push_back(std::async(std::launch::async, fill, slice));
    fill(0);
    Range all = bounds[0];
    for (std::size_t slice = 1; slice < slices; ++slice) {
        others[slice - 1].get();
        all.box.grow(bounds[slice].box);
        all.centroids.grow(bounds[slice].centroids);
    }
    all.begin = 0;
    all.end = count;
    all.items = items;
    return all;
}

} // namespace

Bvh buildBvh(const std::vector<Sphere>& spheres, unsigned threads)
{
    Bvh bvh;
    if (spheres.empty())
        return bvh;
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    const auto items = std::make_unique_for_overwrite<Item[]>(spheres.size());
    const auto scratch = std::make_unique_for_overwrite<Item[]>(spheres.size());
    const Range all = itemsOf(spheres, items.get(), threads);
    bvh.nodes.reserve(2 * spheres.size() - 1);
    bvh.spheres.resize(spheres.size());
    Builder builder(items.get(), scratch.get(), bvh.spheres.data());
    bvh.depth = builder.subtree(all, 1, threads, bvh.nodes);
    return bvh;
}

std::size_t bvhBytesFor(std::size_t sphere_count)
{
    const std::size_t nodes = 2 * std::max<std::size_t>(sphere_count, 1) - 1;
    return nodes * sizeof(rc_bvh_node) + sphere_count * sizeof(std::uint32_t);
}

} // namespace rc
