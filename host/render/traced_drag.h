// A drag's frames in a traced program (kernels/traced_drag.cl). The edited sphere shows in
// reflections anywhere in the frame, so the frame kernels themselves run the drag: the
// first frame renders everything and keeps, for each work-item whose paths meet the edited
// sphere, what its material does not change; the later ones reshade just those
// work-items from it. A work-item keeps at most RC_TRACED_DRAG_HITS hits, and the slots
// take at most kMaxTracedDragBytes; a work-item beyond either traces its paths again.
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/frame_kernels.h"
#include "host/render/pixel_rect.h"
#include "host/render/program_config.h"

#include <cstddef>
#include <vector>

namespace rc {

// The most memory a traced drag's slots may take: 256 MiB, every work-item of a 3840x2160
// frame with two lights in float keeping one hit (10 rows of 16 floats each, 332 MiB,
// would not fit; a quarter of them do, which is more than the AS4 mirrors scene needs).
inline constexpr std::size_t kMaxTracedDragBytes = std::size_t(256) << 20;

class TracedDrag {
public:
    // Binds a drag's arguments for frames that are no drag's (RC_PASS_RENDER).
    // `most_bytes`: the slots' bound (0: kMaxTracedDragBytes)
    TracedDrag(const cl::Context& context, const cl::Device& device, const ProgramConfig& config,
               std::size_t most_bytes, FrameKernels& kernels);

    // The camera or the size changed: what was kept no longer holds.
    void forget() { recorded_ = false; }

    // Before a drag's frame of width x height (rows of row_pitch pixels): sets its pass.
    // Returns false where nothing can change (no path meets the edited sphere), and the
    // frame need not run.
    bool begin(const cl::CommandQueue& queue, int width, int height, unsigned row_pitch,
               FrameKernels& kernels);
    // The pixels the frame between begin() and end() must run on: in a reshade the work-items
    // that meet the edited sphere (the only ones it changes), else the whole frame.
    PixelRect passPixels() const;
    // After it: the pixels that may have changed. Sets the pass back to RC_PASS_RENDER.
    PixelRect end(const cl::CommandQueue& queue, FrameKernels& kernels);
    // Where the frame between them failed: nothing kept, and the pass back to RC_PASS_RENDER.
    void abandon(FrameKernels& kernels);

    // slots the last record pass could keep (for the tests)
    std::size_t capacity() const { return capacity_; }

private:
    void setPass(cl_uint pass, FrameKernels& kernels);
    void allocate(std::size_t items, FrameKernels& kernels);

    cl::Context context_;
    cl::Device device_;
    ProgramConfig config_;
    std::size_t most_bytes_;
    cl::Buffer slot_of_item_, slots_, next_slot_, rect_;
    std::size_t items_ = 0, capacity_ = 0;
    // RC_DRAG_NO_EDITED_HIT for every index entry, what a record pass starts from: a
    // work-item that sees only background writes nothing (kernels/tile_frame.cl)
    std::vector<cl_int> no_edited_hits_;
    int width_ = 0, height_ = 0;
    bool recorded_ = false; // the slots hold this camera and size
    cl_uint pass_ = 0;
    PixelRect changed_; // the pixels of the work-items that meet the edited sphere
};

} // namespace rc
