// Turning a scene's structure and a device's abilities into the options a program is
// built with (host/opencl/program.h builds it).
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/precision.h"
#include "host/scene/scene.h"
#include "host/tiles/tile_binning.h"
#include "host/tiles/tile_grid.h"

#include <string>

namespace rc {

// Everything the program is specialised on. Per-frame values (the edited sphere's ksm/ksp, the
// image size) are kernel arguments instead, so changing them never rebuilds.
// The sphere count is not among them beyond a handful (the all-spheres loop is unrolled
// for up to kMaxUnrolledSpheres), so build time does not grow with the scene.
struct ProgramConfig {
    unsigned lanes = 1; // pixels per work-item, 1/2/4/8/16
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    ExtendedPath extended = ExtendedPath::None; // precise float kernels only
    bool fused_multiply_add = false; // CL_FP_FMA in hardware: float-float's products use it
    // clang's vector reductions for the lanes' any/all: PoCL makes them mask tests.
    // Workaround (rusticl, Mesa 22.3): not for drivers that go through SPIR-V, whose
    // translator refuses them.
    bool mask_reductions = false;
    unsigned unrolled_spheres = 0; // the all-spheres loop's count at build time; 0: an argument
    unsigned directional_count = 0;
    unsigned point_count = 0;
    bool spheres_in_constant = true; // __constant where it fits the device, else __global
    bool lights_in_constant = true;
    // The tiled kernels' tile, a build constant so that a work-item finds its tile with
    // shifts (or a multiply) instead of two integer divisions (docs/performance.md, *The AS4
    // frame*).
    TileSize tile{};
    int highlight_floor_log2 = 0; // host/render/highlight_floor.h
    // shadow and reflected rays (kernels/trace.cl), where some light casts shadows or some
    // material reflects; the reflections a path takes at most (0: shadows only)
    bool traced = false;
    bool shadows = false; // some light casts shadows: a traced program's shadow rays
    unsigned max_depth = 0;
    bool bvh = false; // a tracing program's secondary rays walk the BVH (kernels/bvh.cl)
    // a tracing program's shadow rays towards point lights take the lights' cell lists
    // (kernels/light_lists.cl)
    bool light_lists = false;
    std::size_t edited_sphere = 0; // RC_EDITED_SPHERE: Scene::edited_sphere
    // AVX-512's instructions where the kernel compiler targets them (host/opencl/kernel_path.h);
    // false: the portable code everywhere
    bool avx512_allowed = true;

    bool operator==(const ProgramConfig&) const = default;
};

inline constexpr unsigned kMaxLanes = 16;
// Every CPU runtime measured (PoCL, Intel's, rusticl on llvmpipe) is fastest at 16 lanes,
// though Intel's and rusticl report a preferred float width of 1 (docs/performance.md,
// *OpenCL implementations*).
inline constexpr unsigned kCpuLaneGuess = 16;

bool isSupportedLaneCount(unsigned lanes);

// The lane count to use before any is measured: a GPU's preferred vector width (1 on
// those seen: scalar work-items), kCpuLaneGuess on a CPU device.
unsigned startingLaneGuess(const cl::Device& device, KernelArithmetic arithmetic);
inline constexpr unsigned kMaxUnrolledSpheres = 8;

// What a program is asked for; the rest comes from the scene and the device.
// Whether shadow and reflected rays walk a BVH (host/accel/bvh.h) or test every sphere.
enum class SecondaryRays {
    Auto,       // the BVH from kBvhFromSpheres spheres on
    AllSpheres, // every sphere, whatever the scene
    Bvh,        // the BVH, whatever the scene (the tests compare the two)
};

// Where Auto takes the BVH: docs/performance.md, *Shadows and mirrors*, has the
// measurement.
inline constexpr std::size_t kBvhFromSpheres = 16;

// Whether shadow rays towards point lights take the lights' cell lists
// (host/accel/light_lists.h) or the secondary rays' query (the BVH or every sphere).
enum class ShadowLists {
    Auto, // the lists from kLightListsFromSpheres spheres on
    Off,
    On, // whatever the scene (the tests compare the ways)
};

// Where Auto takes the lights' lists: docs/performance.md, *Shadows and mirrors*, has the
// measurement.
inline constexpr std::size_t kLightListsFromSpheres = 16;

struct ProgramRequest {
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    unsigned lanes = 0;                    // 0: startingLaneGuess()
    std::size_t constant_memory_limit = 0; // 0: CL_DEVICE_MAX_CONSTANT_BUFFER_SIZE
    ExtendedPath extended = ExtendedPath::None;
    TileSize tile{};
    bool avx512 = true; // false: the portable code even where AVX-512 is there
    SecondaryRays secondary = SecondaryRays::Auto;
    ShadowLists shadow_lists = ShadowLists::Auto;
};

// The configuration for `scene` on `device`. Double, or an fp64 extended path, throws
// RuntimeFailure where the device has no fp64; an extended path outside the precise
// float kernel is a UsageError, and so is a RAYCASTER_AVX512 value other than 0/off/1/on.
ProgramConfig configureProgram(const Scene& scene, const cl::Device& device,
                               const ProgramRequest& request);

// "-DRC_LANES=16 -DRC_USE_DOUBLE=0 ...". Fast mode is RC_FAST=1 alone, never
// -cl-fast-relaxed-math: that lets a compiler reassociate each kernel its own way, and
// Intel's runtime then gives the tiled and the all-spheres kernels different pixels.
std::string buildOptions(const ProgramConfig& config);

// What the tile lists must allow for the rounding of a program of `arithmetic`.
BinningTolerance binningToleranceFor(KernelArithmetic arithmetic);

} // namespace rc
