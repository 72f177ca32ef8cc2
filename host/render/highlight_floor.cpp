#include "host/render/highlight_floor.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace rc {

namespace {

double largestChannel(const Rgb& c)
{
    return std::max({c.x, c.y, c.z});
}

// The largest ks S over the spheres and any metalness.
double largestSpecularReflectance(const Scene& scene)
{
    double most = 0;
    for (const Sphere& s : scene.spheres)
        most = std::max(most, s.material.ks * std::max(1.0, largestChannel(s.color)));
    return most;
}

double largestLightIntensity(const Scene& scene)
{
    double most = 0;
    for (const auto& light : scene.lights)
        std::visit(
            [&](const auto& l) {
                using Kind = std::decay_t<decltype(l)>;
                if constexpr (!std::is_same_v<Kind, AmbientLight>)
                    most = std::max(most, largestChannel(l.color));
            },
            light);
    return most;
}

} // namespace

int highlightFloorLog2(const Scene& scene)
{
    const double scale = largestSpecularReflectance(scene) * largestLightIntensity(scene);
    if (!(scale > 1))
        return kHighlightDroppedLog2;
    return kHighlightDroppedLog2 - int(std::ceil(std::log2(scale)));
}

} // namespace rc
