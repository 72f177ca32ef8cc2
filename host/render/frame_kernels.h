// The program's three entry kernels and their arguments. They share one parameter list
// (kernels/entry_parameters.cl), so each argument is set once, by name, for all of them.
#pragma once

#include "host/opencl/opencl.h"

namespace rc {

// RC_ENTRY_PARAMETERS, in order.
enum EntryArg : cl_uint {
    kArgCamera,
    kArgSpheres,
    kArgLights,
    kArgCameraLo,
    kArgSpheresLo,
    kArgLightsLo,
    kArgSphereCount,
    kArgExtendedSpheres,
    kArgExtendedCount,
    kArgTileOffsets,
    kArgTileEntries,
    kArgExtendedOffsets,
    kArgExtendedEntries,
    kArgTileColumns,
    kArgFirstKsm,
    kArgFirstKsp,
    kArgWidth,
    kArgHeight,
    kArgRowPitch,
    kArgPixels,
    kArgMirrors,
    kArgBvhNodes,
    kArgBvhSpheres,
    kArgLightOffsets,
    kArgLightEntries,
    kArgCasterOffsets, // host/accel/shadow_casters.h
    kArgCasters,
    kArgRayCounts,
    kArgCountRays,
    kArgDragSlotOfItem, // a traced drag's memory (host/render/traced_drag.h)
    kArgDragSlots,
    kArgDragCapacity,
    kArgDragNextSlot,
    kArgDragRect,
    kArgDragPass,
    kArgFirstColumn, // the work-item global id (0, 0) renders: a traced drag's reshade
    kArgFirstRow,    // launches only its part of the frame (TracedDrag::passPixels)
    kEntryArgCount,
};

// render_tile_subset's own, after the shared ones.
enum SubsetArg : cl_uint {
    kSubsetTiles = kEntryArgCount, // the tiles to render
    kSubsetTerms, // what a drag keeps of the edited sphere's pixels (drag_terms.cl)
    kSubsetSpans, // where those pixels are
    kSubsetPass,  // which of RC_PASS_RENDER/RECORD/RESHADE to run
};

class FrameKernels {
public:
    explicit FrameKernels(const cl::Program& program);

    // One shared argument, for every entry kernel.
    template <class Value> void set(EntryArg arg, const Value& value)
    {
        frame_.setArg(arg, value);
        tiles_.setArg(arg, value);
        subset_.setArg(arg, value);
    }
    template <class Value> void setSubset(SubsetArg arg, const Value& value)
    {
        subset_.setArg(arg, value);
    }

    const cl::Kernel& allSpheres() const { return frame_; } // render_frame
    const cl::Kernel& tiles() const { return tiles_; }      // render_tiles
    const cl::Kernel& subset() const { return subset_; }    // render_tile_subset

private:
    cl::Kernel frame_, tiles_, subset_;
};

} // namespace rc
