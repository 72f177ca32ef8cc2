#include "host/render/traced_drag.h"

#include "kernels/raycaster_types.h"

#include <algorithm>
#include <array>
#include <climits>

namespace rc {

namespace {

std::size_t realBytes(const ProgramConfig& config)
{
    return config.arithmetic == KernelArithmetic::Double ? sizeof(double) : sizeof(float);
}

} // namespace

TracedDrag::TracedDrag(const cl::Context& context, const cl::Device& device,
                       const ProgramConfig& config, std::size_t most_bytes, FrameKernels& kernels)
    : context_(context), device_(device), config_(config),
      most_bytes_(most_bytes ? most_bytes : kMaxTracedDragBytes)
{
    allocate(0, kernels);
    setPass(RC_PASS_RENDER, kernels);
}

// The pass's argument, and the work-item its launch starts from (passPixels).
void TracedDrag::setPass(cl_uint pass, FrameKernels& kernels)
{
    pass_ = pass;
    const PixelRect launched = passPixels();
    kernels.set(kArgDragPass, pass_);
    kernels.set(kArgFirstColumn, cl_uint(launched.x0) / config_.lanes);
    kernels.set(kArgFirstRow, cl_uint(launched.y0));
}

PixelRect TracedDrag::passPixels() const
{
    return pass_ == RC_PASS_RESHADE ? changed_ : wholeFrame(width_, height_);
}

// An index entry for each of `items` work-items, and as many slots as fit the bound; one
// of each before any drag (OpenCL has no empty buffers).
void TracedDrag::allocate(std::size_t items, FrameKernels& kernels)
{
    const std::size_t lights = config_.directional_count + config_.point_count;
    const std::size_t slot_bytes = RC_TRACED_DRAG_ROWS(lights) * config_.lanes * realBytes(config_);
    const std::size_t most =
        std::min<std::size_t>(most_bytes_, device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>());
    const std::size_t capacity = std::min(items, most / slot_bytes);
    // made before any member changes, so that a failed allocation leaves the last ones bound
    cl::Buffer slot_of_item(context_, CL_MEM_READ_WRITE,
                            sizeof(cl_int) * std::max<std::size_t>(items, 1));
    cl::Buffer slots(context_, CL_MEM_READ_WRITE, slot_bytes * std::max<std::size_t>(capacity, 1));
    cl::Buffer next_slot(context_, CL_MEM_READ_WRITE, sizeof(cl_uint));
    cl::Buffer rect(context_, CL_MEM_READ_WRITE, sizeof(cl_int) * RC_DRAG_RECT_ENTRIES);
    slot_of_item_ = std::move(slot_of_item);
    slots_ = std::move(slots);
    next_slot_ = std::move(next_slot);
    rect_ = std::move(rect);
    items_ = items;
    capacity_ = capacity;
    no_edited_hits_.assign(std::max<std::size_t>(items, 1), RC_DRAG_NO_EDITED_HIT);
    kernels.set(kArgDragSlotOfItem, slot_of_item_);
    kernels.set(kArgDragSlots, slots_);
    kernels.set(kArgDragCapacity, cl_uint(capacity_));
    kernels.set(kArgDragNextSlot, next_slot_);
    kernels.set(kArgDragRect, rect_);
}

bool TracedDrag::begin(const cl::CommandQueue& queue, int width, int height, unsigned row_pitch,
                       FrameKernels& kernels)
{
    if (recorded_ && width == width_ && height == height_) {
        if (changed_.empty())
            return false;
        setPass(RC_PASS_RESHADE, kernels);
        return true;
    }
    const std::size_t items = std::size_t(row_pitch / config_.lanes) * std::size_t(height);
    if (items != items_)
        allocate(items, kernels);
    width_ = width;
    height_ = height;
    // Set by writes, from static memory since they do not wait. Workaround (Oclgrind 21.10):
    // it does not take a fill as initialising a buffer.
    static const cl_uint kFirstSlot = 0;
    static const std::array<cl_int, RC_DRAG_RECT_ENTRIES> kNothing{INT_MAX, INT_MAX, 0, 0};
    queue.enqueueWriteBuffer(next_slot_, CL_FALSE, 0, sizeof(kFirstSlot), &kFirstSlot);
    queue.enqueueWriteBuffer(rect_, CL_FALSE, 0, sizeof(kNothing), kNothing.data());
    // waited for: a frame that fails before the record pass's end must not leave the write
    // reading a vector that a later allocate() replaces
    queue.enqueueWriteBuffer(slot_of_item_, CL_TRUE, 0, sizeof(cl_int) * no_edited_hits_.size(),
                             no_edited_hits_.data());
    setPass(RC_PASS_RECORD, kernels);
    return true;
}

void TracedDrag::abandon(FrameKernels& kernels)
{
    recorded_ = false;
    setPass(RC_PASS_RENDER, kernels);
}

PixelRect TracedDrag::end(const cl::CommandQueue& queue, FrameKernels& kernels)
{
    const bool reshade = pass_ == RC_PASS_RESHADE;
    setPass(RC_PASS_RENDER, kernels);
    if (reshade)
        return changed_;
    std::array<cl_int, RC_DRAG_RECT_ENTRIES> rect{};
    queue.enqueueReadBuffer(rect_, CL_TRUE, 0, sizeof(rect), rect.data());
    changed_ = {rect[0], rect[1], std::min(rect[2], width_), std::min(rect[3], height_)};
    if (changed_.empty())
        changed_ = {};
    recorded_ = true;
    return wholeFrame(width_, height_); // the record pass renders every pixel
}

} // namespace rc
