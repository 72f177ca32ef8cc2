// A drag's frames where only the edited sphere's material changes and eye rays are all a frame
// casts: render_tile_subset (kernels/tile_frame.cl) redraws just the tiles whose lists hold
// the edited sphere. Its first frame keeps what the edited sphere's shading has that the material
// does not change, where that fits, and the later ones reshade only the edited sphere's pixels from
// it (kernels/drag_terms.cl).
#pragma once

#include "host/image/image.h"
#include "host/opencl/opencl.h"
#include "host/render/frame_kernels.h"
#include "host/render/frame_memory.h"
#include "host/render/launch_policy.h"
#include "host/render/pixel_rect.h"
#include "host/render/program_config.h"
#include "host/render/tile_subset.h"

#include <cstdint>
#include <vector>

namespace rc {

class TileDrag {
public:
    // `reshade`: false renders the edited sphere's tiles again each frame (to measure the gain)
    TileDrag(const cl::Context& context, const cl::Device& device, const ProgramConfig& config,
             bool reshade);

    // The tiles a drag redraws at the current camera and size; what was kept is dropped.
    void setTiles(const TileGrid& grid, const std::vector<std::uint32_t>& tiles,
                  FrameKernels& kernels);

    // One frame after a change of the edited sphere's material, into the frame `out` already holds;
    // returns the pixels that may have changed.
    PixelRect render(const cl::CommandQueue& queue, FrameKernels& kernels, LaunchPolicy& launch,
                     FrameMemory& memory, Image& out);

private:
    void allocateTerms(FrameKernels& kernels);
    PixelRect readEditedSphereRect(const cl::CommandQueue& queue);

    cl::Context context_;
    cl::Device device_;
    ProgramConfig config_;
    bool reshade_;
    TileSubset tiles_;             // the tiles that list the edited sphere
    cl::Buffer tile_list_;         // the same, for the subset kernel
    PixelRect tiles_rect_;         // the pixels of those tiles, as one rectangle
    cl::Buffer terms_;             // what a drag keeps of their pixels (kernels/drag_terms.cl)
    cl::Buffer spans_;             // and where the edited sphere is nearest among them
    PixelRect edited_sphere_rect_; // those pixels, as one rectangle, once recorded
    bool terms_fit_ = false;       // within kMaxDragTermBytes, so a drag records them
    bool terms_ready_ = false;     // recorded for this camera and size
};

} // namespace rc
