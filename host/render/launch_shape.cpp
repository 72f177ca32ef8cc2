#include "host/render/launch_shape.h"

namespace rc {

std::string describe(GroupShape shape)
{
    return shape.byDriver() ? "driver"
                            : std::to_string(shape.width) + "x" + std::to_string(shape.height);
}

} // namespace rc
