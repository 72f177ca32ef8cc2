#include "host/render/launch_policy.h"

#include "host/render/round_up.h"

#include <algorithm>
#include <stdexcept>

namespace rc {

namespace {

constexpr unsigned kCpuGroupWidth = 8; // work-items (each RC_LANES pixels wide)
constexpr unsigned kCpuGroupHeight = 1;
constexpr unsigned kScalarGroupWidth = 16; // work-items, one pixel each
constexpr unsigned kScalarGroupHeight = 8;

} // namespace

LaunchPolicy::LaunchPolicy(const cl::Device& device, unsigned lanes, TileSize tile,
                           std::optional<GroupShape> group)
    : device_(device), lanes_(lanes), tile_(tile), group_(group)
{
}

// The launch shape: the one asked for or measured where the kernel can take it, else the
// default. On a CPU device (lanes > 1) the default work-group is fixed, so that PoCL
// compiles one work-group function for every image size (a compile each time it meets a
// new local size; a resizing window would pay it per size) and the global size is padded to
// it; the kernel skips work-items past the image. 8x1 is as fast as PoCL's own choice at
// small and 4K sizes alike (docs/experiments.md). Scalar work-items (GPUs) get 16x8 groups,
// which lie inside one tile of the default 16x16, so a group walks one list; either shape only
// where the kernel's CL_KERNEL_WORK_GROUP_SIZE allows it, else the driver's choice.
cl::NDRange LaunchPolicy::frameShape(const cl::Kernel& kernel) const
{
    const std::size_t most = kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device_);
    if (group_ && group_->byDriver())
        return cl::NullRange;
    if (group_ && fits(*group_, most))
        return cl::NDRange(group_->width, group_->height);
    if (lanes_ > 1)
        return most >= kCpuGroupWidth * kCpuGroupHeight
                   ? cl::NDRange(kCpuGroupWidth, kCpuGroupHeight)
                   : cl::NullRange;
    const bool inside_tiles =
        tile_.width % kScalarGroupWidth == 0 && tile_.height % kScalarGroupHeight == 0;
    return inside_tiles && most >= kScalarGroupWidth * kScalarGroupHeight
               ? cl::NDRange(kScalarGroupWidth, kScalarGroupHeight)
               : cl::NullRange;
}

// The subset kernel's groups: inside one tile, about as many work-items as the frame
// kernels' groups, one shape for every image size.
cl::NDRange LaunchPolicy::tileShape(const cl::Kernel& kernel) const
{
    const unsigned across = unsigned(tile_.width) / lanes_; // work-items per tile row
    const unsigned wanted = group_ && !group_->byDriver() ? group_->workItems()
                            : lanes_ > 1                  ? kCpuGroupWidth * kCpuGroupHeight
                                                          : kScalarGroupWidth * kScalarGroupHeight;
    unsigned rows = std::max(1u, std::min(unsigned(tile_.height), wanted / across));
    while (unsigned(tile_.height) % rows != 0)
        --rows;
    const std::size_t most = kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device_);
    return across * rows <= most ? cl::NDRange(across, rows, 1) : cl::NDRange(cl::NullRange);
}

// Within the kernel's `most` work-items and the device's largest size in each dimension.
bool LaunchPolicy::fits(GroupShape shape, std::size_t most) const
{
    const auto sides = device_.getInfo<CL_DEVICE_MAX_WORK_ITEM_SIZES>();
    return shape.workItems() <= most && sides.size() >= 2 && shape.width <= sides[0] &&
           shape.height <= sides[1];
}

const cl::NDRange& LaunchPolicy::shapeOf(const cl::Kernel& kernel, bool tiles)
{
    for (Known& known : known_) {
        if (known.kernel == kernel())
            return known.shape;
        if (known.kernel == nullptr) {
            known.shape = tiles ? tileShape(kernel) : frameShape(kernel);
            known.kernel = kernel();
            return known.shape;
        }
    }
    throw std::logic_error("LaunchPolicy: more kernels than it keeps shapes for");
}

GroupShape LaunchPolicy::enqueueFrame(const cl::CommandQueue& queue, const cl::Kernel& kernel,
                                      unsigned columns, unsigned rows)
{
    const cl::NDRange& local = shapeOf(kernel, false);
    if (local.dimensions() == 0) {
        queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(columns, rows),
                                   cl::NullRange);
        return kDriversGroup;
    }
    const cl::NDRange global(roundUp(columns, unsigned(local[0])),
                             roundUp(rows, unsigned(local[1])));
    queue.enqueueNDRangeKernel(kernel, cl::NullRange, global, local);
    return {unsigned(local[0]), unsigned(local[1])};
}

void LaunchPolicy::enqueueTiles(const cl::CommandQueue& queue, const cl::Kernel& kernel,
                                std::size_t tile_count)
{
    const cl::NDRange global(unsigned(tile_.width) / lanes_, unsigned(tile_.height),
                             cl::size_type(tile_count));
    queue.enqueueNDRangeKernel(kernel, cl::NullRange, global, shapeOf(kernel, true));
}

} // namespace rc
