// The scene model: what the assignment describes, as plain validated data.
#pragma once

#include "host/scene/vec3.h"

#include <map>
#include <string>
#include <variant>
#include <vector>

namespace rc {

using Rgb = Vec3; // linear colour, components usually in [0, 1]

struct Material {
    double ka = 0;   // ambient reflectance
    double kd = 0;   // diffuse reflectance
    double ks = 0;   // specular reflectance
    double ksp = 1;  // Phong exponent (smoothness), >= 0
    double ksm = 0;  // metalness in [0, 1]: 0 highlight takes the light's colour, 1 the object's
    Rgb kr{0, 0, 0}; // mirror reflectance per channel, >= 0; zero: the material reflects nothing
};

struct Sphere {
    Vec3 center;
    double radius = 1;
    Rgb color;
    Material material;
};

struct AmbientLight {
    Rgb color;
};

// Photons travel along `direction` (docs/spec.md, "Shading": the vector towards it is -direction).
struct DirectionalLight {
    Vec3 direction;
    Rgb color;
    // lights only what no sphere hides from it (docs/spec.md, "Shadows and mirrors")
    bool shadows = false;
};

// No distance fall-off.
struct PointLight {
    Vec3 position;
    Rgb color;
    bool shadows = false;
};

// The eye and the four viewport corners of the assignment's formula (4).
using Light = std::variant<AmbientLight, DirectionalLight, PointLight>;

struct Camera {
    Vec3 eye;
    Vec3 lower_left, upper_left, lower_right, upper_right;
};

inline constexpr int kDefaultMaxDepth = 5;
inline constexpr int kMostMaxDepth = 16;

struct Scene {
    Camera camera;
    Rgb background;                   // what a ray that hits nothing shows
    std::vector<Sphere> spheres;      // spheres[0] is "sphere 1"
    std::vector<Light> lights;        // in the order the scene lists them
    int max_depth = kDefaultMaxDepth; // the most mirror reflections a path takes, 0..16
    // The sphere whose ksm and ksp the viewer's right-drag and --ksm/--ksp edit, an index
    // into `spheres`: sphere 1 as the assignment has it, unless --edit or a click picks
    // another. Kernels are built for it (RC_EDITED_SPHERE).
    std::size_t edited_sphere = 0;
};

// Whether the material reflects at all: some channel of its kr is not zero.
inline bool isMirror(const Material& m)
{
    return m.kr.x != 0 || m.kr.y != 0 || m.kr.z != 0;
}

// Whether any light casts shadows.
bool castsShadows(const Scene& scene);

// Whether a path can reflect: some material's kr is non-zero and max_depth > 0.
bool reflects(const Scene& scene);

// The scene's lights of one kind, in order.
template <class Kind> std::vector<Kind> lightsOf(const Scene& scene)
{
    std::vector<Kind> out;
    for (const Light& l : scene.lights)
        if (const Kind* k = std::get_if<Kind>(&l))
            out.push_back(*k);
    return out;
}

// The AS4 scene of docs/spec.md, "The default scene".
Scene as4Scene();

inline constexpr int kAs4ImageSize = 512;

// A scene file's numbers whose literal is not zero but whose double is: "1e-400" by its
// JSON path ("spheres[0].radius").
using UnderflowedLiterals = std::map<std::string, std::string>;

// Throws UsageError naming `origin`, the field and the allowed range for the first
// value that breaks the model (non-finite numbers, radius <= 0, ksm outside [0,1] ...).
// A refused value that is a literal in `underflowed` is named as written, with its
// underflow.
void validateScene(const Scene& scene, const std::string& origin,
                   const UnderflowedLiterals* underflowed = nullptr);

// The camera's part of validateScene, for a camera given on its own (--camera).
void validateCamera(const Camera& camera, const std::string& origin);

} // namespace rc
