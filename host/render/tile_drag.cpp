#include "host/render/tile_drag.h"

#include "host/opencl/read_only_buffer.h"
#include "kernels/raycaster_types.h"

#include <algorithm>

namespace rc {

namespace {

// The most memory a drag's recorded terms may take (kernels/drag_terms.cl): 256 MiB, what
// every pixel of a 3840x2160 frame needs with five lights (eight floats each). Beyond it (or
// the device's largest allocation) a drag renders the edited sphere's tiles again each frame
// instead.
constexpr std::size_t kMaxDragTermBytes = std::size_t(256) << 20;

} // namespace

TileDrag::TileDrag(const cl::Context& context, const cl::Device& device,
                   const ProgramConfig& config, bool reshade)
    : context_(context), device_(device), config_(config), reshade_(reshade)
{
}

void TileDrag::setTiles(const TileGrid& grid, const std::vector<std::uint32_t>& tiles,
                        FrameKernels& kernels)
{
    tiles_ = {grid, tiles, config_.lanes};
    tile_list_ = readOnlyBuffer(context_, tiles);
    kernels.setSubset(kSubsetTiles, tile_list_);
    tiles_rect_ = tiles_.rectangle();
    allocateTerms(kernels);
}

// Room for what a drag keeps of every pixel of the changed tiles, where it fits.
void TileDrag::allocateTerms(FrameKernels& kernels)
{
    const std::size_t real_bytes =
        config_.arithmetic == KernelArithmetic::Double ? sizeof(double) : sizeof(float);
    const std::size_t terms = RC_DRAG_TERM_COUNT(config_.directional_count + config_.point_count);
    const std::size_t items = tiles_.workItemCount();
    const std::size_t bytes = items * config_.lanes * terms * real_bytes;
    const std::size_t limit =
        std::min<std::size_t>(kMaxDragTermBytes, device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>());
    terms_ready_ = false;
    terms_fit_ = reshade_ && bytes > 0 && bytes <= limit;
    terms_ = cl::Buffer(context_, CL_MEM_READ_WRITE, terms_fit_ ? bytes : real_bytes);
    const std::size_t span_bytes = sizeof(cl_int) * TileSubset::kSpanEntries;
    spans_ = cl::Buffer(context_, CL_MEM_READ_WRITE, span_bytes * (terms_fit_ ? items : 1));
    kernels.setSubset(kSubsetTerms, terms_);
    kernels.setSubset(kSubsetSpans, spans_);
}

// Once the record pass is done: the pixels where the edited sphere is nearest, as one rectangle.
PixelRect TileDrag::readEditedSphereRect(const cl::CommandQueue& queue)
{
    std::vector<std::int32_t> spans(TileSubset::kSpanEntries * tiles_.workItemCount());
    queue.enqueueReadBuffer(spans_, CL_TRUE, 0, sizeof(cl_int) * spans.size(), spans.data());
    return tiles_.rectangleOfSpans(spans);
}

PixelRect TileDrag::render(const cl::CommandQueue& queue, FrameKernels& kernels,
                           LaunchPolicy& launch, FrameMemory& memory, Image& out)
{
    if (tiles_.tiles.empty() || (terms_ready_ && edited_sphere_rect_.empty()))
        return {}; // the edited sphere is nowhere nearest
    // the drag's first frame keeps what the later ones reshade from, where it fits
    const cl_uint pass = terms_ready_ ? RC_PASS_RESHADE
                         : terms_fit_ ? RC_PASS_RECORD
                                      : RC_PASS_RENDER;
    kernels.setSubset(kSubsetPass, pass);
    launch.enqueueTiles(queue, kernels.subset(), tiles_.tiles.size());
    if (pass == RC_PASS_RECORD)
        edited_sphere_rect_ = readEditedSphereRect(queue);
    // pixels other than the edited sphere's come out as they were
    const PixelRect changed = pass == RC_PASS_RENDER ? tiles_rect_ : edited_sphere_rect_;
    memory.read(queue, out, changed);
    terms_ready_ = terms_fit_;
    return changed;
}

} // namespace rc
