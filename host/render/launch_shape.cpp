#include "host/render/launch_shape.h"

namespace rc {

std::string describe(GroupShape shape)
{
    return shape.byDriver() ? "driver"
                            : std::to_string(shape.width) + "x" + std::to_string(shape.height);
}

std::string describe(const std::optional<GroupShape>& group)
{
    return group ? describe(*group) : "default";
}

} // namespace rc
