// How the frame kernels are launched: the work-group shape of each (asked for, measured or
// the default) and the global size padded to it.
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/launch_shape.h"
#include "host/tiles/tile_grid.h"

#include <cstddef>
#include <optional>

namespace rc {

class LaunchPolicy {
public:
    // `group`: the shape asked for or measured (none: the default for `lanes`)
    LaunchPolicy(const cl::Device& device, unsigned lanes, TileSize tile,
                 std::optional<GroupShape> group);

    // A whole-frame kernel over `columns` x `rows` work-items; returns the group shape it
    // launched with (kDriversGroup where the driver chose).
    GroupShape enqueueFrame(const cl::CommandQueue& queue, const cl::Kernel& kernel,
                            unsigned columns, unsigned rows);
    // render_tile_subset over `tile_count` tiles, one slice of the global size each.
    void enqueueTiles(const cl::CommandQueue& queue, const cl::Kernel& kernel,
                      std::size_t tile_count);

    const std::optional<GroupShape>& group() const { return group_; }

private:
    cl::NDRange frameShape(const cl::Kernel& kernel) const;
    cl::NDRange tileShape(const cl::Kernel& kernel) const;
    bool fits(GroupShape shape, std::size_t most) const;
    const cl::NDRange& shapeOf(const cl::Kernel& kernel, bool tiles);

    cl::Device device_;
    unsigned lanes_;
    TileSize tile_;
    std::optional<GroupShape> group_;
    // Each kernel's shape, asked of the driver on its first launch only, so that a kernel
    // that never runs (the drag's, in a headless run) costs no query.
    struct Known {
        cl_kernel kernel = nullptr;
        cl::NDRange shape;
    };
    static constexpr std::size_t kKernels = 3;
    Known known_[kKernels];
};

} // namespace rc
