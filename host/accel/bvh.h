// A bounding-volume hierarchy over a scene's spheres, for rays that leave the eye's frustum
// (shadow and reflected rays): camera-independent, built once per scene. Binned SAH (Wald,
// "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007) over the spheres'
// centroids, O(n log n), with a median split past kSahDepth levels so that the depth, and
// the kernel's traversal stack, stay bounded for any input. Large subtrees build on threads
// of their own. Laid out for the device
// (kernels/raycaster_types.h's rc_bvh_node): depth first, a node's left child right after
// it; float boxes rounded outwards, so that each holds its spheres exactly.
#pragma once

#include "host/scene/scene.h"
#include "kernels/raycaster_types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rc {

struct Bvh {
    std::vector<rc_bvh_node> nodes;     // nodes[0] is the root
    std::vector<std::uint32_t> spheres; // the leaves' sphere indices, leaf by leaf
    unsigned depth = 0;                 // the most nodes on a path from the root, root included
};

// Levels built by the surface-area heuristic; below them, splits at the median.
inline constexpr unsigned kSahDepth = 32;
// The most spheres a leaf holds.
inline constexpr std::size_t kMaxLeafSpheres = 4;
// The deepest tree buildBvh makes (kSahDepth, then halving down to a leaf, for 2^32
// spheres): the kernel's traversal stack holds this many nodes (RC_BVH_STACK).
inline constexpr unsigned kMaxBvhDepth = RC_BVH_STACK;

// On `threads` threads (0: the hardware's), the same tree for any number.
Bvh buildBvh(const std::vector<Sphere>& spheres, unsigned threads = 0);

// The bytes a BVH over `sphere_count` spheres takes on the device, at most.
std::size_t bvhBytesFor(std::size_t sphere_count);

} // namespace rc
