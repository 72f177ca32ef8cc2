// Whether float is enough for a scene: "model only what a scene needs". The default
// (precise) mode renders in float unless this says the scene is beyond it; then it uses
// fp64 where the device has it, or warns.
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/precision.h"
#include "host/scene/scene.h"

#include <string>
#include <vector>

namespace rc {

// How far float rounding in the kernel can move what a pixel shows, worst sphere first.
// Both are estimates from the scene's geometry (see conditioning.cpp for the model);
// each is compared with a limit that the hard-case scenes calibrate.
struct FloatConditioning {
    double normal_error = 0;     // error of a hit's normal, radians, amplified by the highlight
    double silhouette_error = 0; // error of a silhouette's position, in pixels
    double clearance_error = 0;  // relative error of |e - c|^2 - r^2 (eye close to the surface)
    std::size_t worst_sphere = 0;
    bool beyond_float = false;
};

// Which exponent the edited sphere is judged with: the one it has (a headless frame renders just
// that), or the highest a drag in the viewer can give it (kDraggableKsp).
enum class EditedSphereExponent {
    AsGiven,
    Draggable,
};

// The viewer lets a drag take the edited sphere's exponent this high.
inline constexpr double kDraggableKsp = 1000;

FloatConditioning assessFloatConditioning(const Scene& scene, int width, int height,
                                          EditedSphereExponent exponent);

// The same model for the extended path's rounding (kernels/extended_real.cl): whether
// even that is not enough for some sphere.
FloatConditioning assessExtendedConditioning(const Scene& scene, int width, int height,
                                             EditedSphereExponent exponent);

// The secondary rays' model, for a traced scene on the extended path: their origins and
// the point lights are float-float positions (kernels/ray_queries.cl), so that a sphere test
// forms o - c within a few float roundings of |o - c|, at most the scene's extent (the box
// of every sphere and point light). That error, relative to the sphere's radius, tilts a
// reflected hit's normal (sharpened by the highlight, as for the eye) and moves a shadow's
// edge. Where it passes the normal limit for some sphere, the extended path is not enough
// for the scene's shadows and reflections.
struct SecondaryConditioning {
    double normal_error = 0; // radians, amplified by the highlight where the scene reflects
    std::size_t worst_sphere = 0;
    bool beyond_float = false;
};
SecondaryConditioning assessSecondaryConditioning(const Scene& scene,
                                                  EditedSphereExponent exponent);

// Per sphere: whether it is beyond float, so that it takes the extended path; except the
// smallest on screen, which together cover a negligible share of the pixels. Cheap (a
// few operations per sphere, and a sort of those beyond): the renderer asks again per
// camera and image size.
std::vector<bool> spheresBeyondFloat(const Scene& scene, int width, int height,
                                     EditedSphereExponent exponent);

// The extended path for this device: fp64 on a CPU device that has it (faster there:
// docs/experiments.md), else float-float.
ExtendedPath preferredExtendedPath(const cl::Device& device);

struct ArithmeticChoice {
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    ExtendedPath extended = ExtendedPath::None; // for the spheres `extended_spheres` names
    ExtendedSpheres extended_spheres = ExtendedSpheres::BeyondFloat;
    std::string note; // one line for the log when the choice is not the obvious one
};

// Resolves --precision for this scene, image size and device. Double without fp64 is a
// RuntimeFailure. A value beyond float's range (float_range.h) renders in fp64 in the
// precise mode; without fp64 it is a RuntimeFailure, and in the fast and float-float
// modes a UsageError. A precise scene with spheres beyond float stays in float, with
// those spheres on the extended path; where even that is not enough, fp64 throughout, or
// without fp64 the extended path with a warning in `note`.
ArithmeticChoice chooseArithmetic(Precision requested, const Scene& scene, int width, int height,
                                  EditedSphereExponent exponent, const cl::Device& device);

// Whether a program of `arithmetic` with the extended path `path` renders what `need` asks
// for at least as precisely: fp64 throughout covers any choice, float with an extended
// path covers float with or without one (its spheres are marked per camera), float alone
// only float alone. For a camera that moves: a new view may need more than the first.
bool coversChoice(KernelArithmetic arithmetic, ExtendedPath path, const ArithmeticChoice& need);

} // namespace rc
