// The secondary rays' BVH (host/accel/bvh.h): every sphere in exactly one leaf, every box
// holding what lies below it (in the device's float boxes), leaves of at most
// kMaxLeafSpheres, the depth within the kernel's stack; on random scenes and the degenerate
// ones: all spheres at one point, one sphere, 400,000 spheres, huge and tiny radii together;
// inner nodes' children ordered along their axis; the same tree on one thread and on
// several.
#include "host/accel/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <utility>

namespace rc {
namespace {

// Whether the device box `n` holds the box [lo, hi] (in double).
bool holds(const rc_bvh_node& n, Vec3 lo, Vec3 hi)
{
    return double(n.lo[0]) <= lo.x && double(n.lo[1]) <= lo.y && double(n.lo[2]) <= lo.z &&
           double(n.hi[0]) >= hi.x && double(n.hi[1]) >= hi.y && double(n.hi[2]) >= hi.z;
}

bool holdsNode(const rc_bvh_node& outer, const rc_bvh_node& inner)
{
    return holds(outer, {inner.lo[0], inner.lo[1], inner.lo[2]},
                 {inner.hi[0], inner.hi[1], inner.hi[2]});
}

void expectWellFormed(const Bvh& bvh, const std::vector<Sphere>& spheres, const std::string& what)
{
    ASSERT_FALSE(bvh.nodes.empty()) << what;
    ASSERT_EQ(bvh.spheres.size(), spheres.size()) << what;
    EXPECT_LE(bvh.depth, kMaxBvhDepth) << what;
    EXPECT_LE(bvh.nodes.size() * sizeof(rc_bvh_node) + bvh.spheres.size() * sizeof(std::uint32_t),
              bvhBytesFor(spheres.size()))
        << what;
    std::vector<int> seen(spheres.size(), 0);
    std::size_t leaf_spheres = 0;
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const rc_bvh_node& n = bvh.nodes[i];
        if (n.count == 0) { // inner: children i + 1 and n.first, inside it
            ASSERT_LT(i + 1, bvh.nodes.size()) << what;
            ASSERT_GT(n.first, i + 1) << what;
            ASSERT_LT(n.first, bvh.nodes.size()) << what;
            EXPECT_TRUE(holdsNode(n, bvh.nodes[i + 1])) << what << ": node " << i;
            EXPECT_TRUE(holdsNode(n, bvh.nodes[n.first])) << what << ": node " << i;
            continue;
        }
        EXPECT_LE(n.count, kMaxLeafSpheres) << what;
        ASSERT_LE(std::size_t(n.first) + n.count, bvh.spheres.size()) << what;
        leaf_spheres += n.count;
        for (std::uint32_t j = n.first; j < n.first + n.count; ++j) {
            const std::uint32_t k = bvh.spheres[j];
            ASSERT_LT(k, spheres.size()) << what;
            ++seen[k];
            const Sphere& s = spheres[k];
            const Vec3 r{s.radius, s.radius, s.radius};
            EXPECT_TRUE(holds(n, s.center - r, s.center + r)) << what << ": sphere " << k;
        }
    }
    EXPECT_EQ(leaf_spheres, spheres.size()) << what;
    for (std::size_t k = 0; k < seen.size(); ++k)
        ASSERT_EQ(seen[k], 1) << what << ": sphere " << k << " is in " << seen[k] << " leaves";
}

// The leaf order's range [first, second) of the spheres below node `i`.
std::pair<std::size_t, std::size_t> sphereRange(const Bvh& bvh, std::size_t i)
{
    const rc_bvh_node& n = bvh.nodes[i];
    if (n.count != 0)
        return {n.first, n.first + n.count};
    return {sphereRange(bvh, i + 1).first, sphereRange(bvh, n.first).second};
}

double meanCentre(const Bvh& bvh, const std::vector<Sphere>& spheres,
                  std::pair<std::size_t, std::size_t> range, int axis)
{
    double sum = 0;
    for (std::size_t j = range.first; j < range.second; ++j) {
        const Vec3 c = spheres[bvh.spheres[j]].center;
        sum += axis == 0 ? c.x : axis == 1 ? c.y : c.z;
    }
    return sum / double(range.second - range.first);
}

// The walk enters an inner node's children nearer first by its axis: its left child's
// spheres lie lower along it, on average, than its right child's.
void expectChildrenOrderedByAxis(const Bvh& bvh, const std::vector<Sphere>& spheres,
                                 const std::string& what)
{
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const rc_bvh_node& n = bvh.nodes[i];
        if (n.count != 0)
            continue;
        ASSERT_LT(n.axis, 3u) << what << ": node " << i;
        EXPECT_LE(meanCentre(bvh, spheres, sphereRange(bvh, i + 1), n.axis),
                  meanCentre(bvh, spheres, sphereRange(bvh, n.first), n.axis))
            << what << ": node " << i;
    }
}

std::vector<Sphere> randomSpheres(unsigned seed, std::size_t n, double min_radius,
                                  double max_radius)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Sphere> spheres(n);
    for (Sphere& s : spheres) {
        s.center = {100 * unit(rng) - 50, 100 * unit(rng) - 50, -100 * unit(rng)};
        s.radius = min_radius * std::pow(max_radius / min_radius, unit(rng));
    }
    return spheres;
}

TEST(Bvh, RandomScenesAreWellFormed)
{
    for (unsigned seed : {1u, 2u, 3u})
        for (std::size_t n : {2u, 5u, 17u, 1000u}) {
            const auto spheres = randomSpheres(seed, n, 0.1, 2);
            const std::string what =
                "seed " + std::to_string(seed) + ", " + std::to_string(n) + " spheres";
            const Bvh bvh = buildBvh(spheres);
            expectWellFormed(bvh, spheres, what);
            expectChildrenOrderedByAxis(bvh, spheres, what);
        }
}

TEST(Bvh, OneSphereIsOneLeaf)
{
    const std::vector<Sphere> one = randomSpheres(4, 1, 1, 1);
    const Bvh bvh = buildBvh(one);
    expectWellFormed(bvh, one, "one sphere");
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].count, 1u);
}

// Every centroid the same: the SAH finds no plane, and the median split (by index) still
// bounds the depth and the leaves.
TEST(Bvh, SpheresAtOnePointStayBounded)
{
    std::vector<Sphere> same = randomSpheres(5, 1000, 0.5, 3);
    for (Sphere& s : same)
        s.center = {1, 2, -3};
    const Bvh bvh = buildBvh(same);
    expectWellFormed(bvh, same, "1000 spheres at one point");
    EXPECT_LE(bvh.depth, 12u); // log2(1000 / 4) + 1, rounded up, and the root
}

TEST(Bvh, HugeAndTinyRadiiTogether)
{
    std::vector<Sphere> mixed = randomSpheres(6, 2000, 1e-3, 3);
    mixed[17].radius = 1e5; // a ground
    mixed[17].center = {0, -1e5 - 2, -10};
    mixed[900].radius = 1e-6;
    const Bvh bvh = buildBvh(mixed);
    expectWellFormed(bvh, mixed, "huge and tiny radii");
    expectChildrenOrderedByAxis(bvh, mixed, "huge and tiny radii");
}

TEST(Bvh, FourHundredThousandSpheres)
{
    const auto many = randomSpheres(7, 400000, 0.01, 0.2);
    const Bvh bvh = buildBvh(many);
    expectWellFormed(bvh, many, "400,000 spheres");
    EXPECT_LE(bvhBytesFor(many.size()), std::size_t(32)
                                            << 20); // 25.6 MB of nodes, 1.6 MB of indices
}

// Subtrees built on threads of their own are renumbered as they join their parent: the
// nodes and the leaves' order are the same for one thread and for several.
TEST(Bvh, ThreadsBuildTheSameTree)
{
    const auto spheres = randomSpheres(8, 100000, 0.01, 0.5);
    const Bvh one = buildBvh(spheres, 1);
    for (unsigned threads : {2u, 3u, 8u}) {
        const Bvh several = buildBvh(spheres, threads);
        expectWellFormed(several, spheres, std::to_string(threads) + " threads");
        ASSERT_EQ(several.nodes.size(), one.nodes.size()) << threads << " threads";
        for (std::size_t i = 0; i < one.nodes.size(); ++i) {
            const rc_bvh_node& a = one.nodes[i];
            const rc_bvh_node& b = several.nodes[i];
            ASSERT_TRUE(a.first == b.first && a.count == b.count && a.axis == b.axis &&
                        std::equal(a.lo, a.lo + 3, b.lo) && std::equal(a.hi, a.hi + 3, b.hi))
                << threads << " threads: node " << i;
        }
        EXPECT_EQ(several.spheres, one.spheres) << threads << " threads";
        EXPECT_EQ(several.depth, one.depth) << threads << " threads";
    }
}

} // namespace
} // namespace rc
