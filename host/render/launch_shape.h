// How a frame kernel is launched: the pixels of one work-item (lanes) and the shape of a
// work-group. Launch tuning measures both; the launch cache keeps what it chose.
#pragma once

#include <optional>
#include <string>

namespace rc {

// A work-group's width and height in work-items; {0, 0} leaves it to the driver (a NULL
// local size, which PoCL compiles again for every new global size).
struct GroupShape {
    unsigned width = 0;
    unsigned height = 0;

    bool byDriver() const { return width == 0 && height == 0; }
    unsigned workItems() const { return width * height; }
    bool operator==(const GroupShape&) const = default;
};

inline constexpr GroupShape kDriversGroup{};

// "8x1", or "driver" for the driver's choice.
std::string describe(GroupShape shape);
// describe(*group), or "default" for the renderer's default shape.
std::string describe(const std::optional<GroupShape>& group);

struct LaunchShape {
    unsigned lanes = 0;
    std::optional<GroupShape> group; // none: the renderer's default shape for these lanes

    bool operator==(const LaunchShape&) const = default;
};

} // namespace rc
