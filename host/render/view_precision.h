// A camera that moves can leave its first view's precision: the precise mode's choice
// (chooseArithmetic) depends on the view, since spheres far from the eye, or large on screen
// far from the origin, leave float's reach. What a renderer's program lacks for a new view.
#pragma once

#include "host/render/conditioning.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"

#include <optional>

namespace rc {

// The precise mode's choice for `view` at this size where `renderer`'s program does not
// cover it (coversChoice), nothing where it does. Throws as chooseArithmetic does.
std::optional<ArithmeticChoice> precisionTheViewLacks(const Renderer& renderer, const Scene& view,
                                                      int width, int height,
                                                      EditedSphereExponent exponent);

// `options` with the arithmetic of `choice`.
RendererOptions withArithmetic(RendererOptions options, const ArithmeticChoice& choice);

} // namespace rc
