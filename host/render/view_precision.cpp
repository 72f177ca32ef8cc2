#include "host/render/view_precision.h"

namespace rc {

std::optional<ArithmeticChoice> precisionTheViewLacks(const Renderer& renderer, const Scene& view,
                                                      int width, int height,
                                                      EditedSphereExponent exponent)
{
    const ArithmeticChoice need =
        chooseArithmetic(Precision::Precise, view, width, height, exponent, renderer.device());
    if (coversChoice(renderer.config().arithmetic, renderer.config().extended, need))
        return std::nullopt;
    return need;
}

RendererOptions withArithmetic(RendererOptions options, const ArithmeticChoice& choice)
{
    options.arithmetic = choice.arithmetic;
    options.extended = choice.extended;
    options.extended_spheres = choice.extended_spheres;
    return options;
}

} // namespace rc
