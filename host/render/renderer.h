// Runs the frame kernel: one program per scene structure and device, buffers and tile
// lists per camera and image size, and per frame only the edited sphere's ksm/ksp and the output.
#pragma once

#include "host/image/image.h"
#include "host/opencl/cache_folder.h"
#include "host/opencl/device.h"
#include "host/opencl/kernel_path.h"
#include "host/opencl/opencl.h"
#include "host/render/conditioning.h"
#include "host/render/eye_ray_tiles.h"
#include "host/render/frame_kernels.h"
#include "host/render/frame_memory.h"
#include "host/render/launch_policy.h"
#include "host/render/launch_shape.h"
#include "host/render/pixel_rect.h"
#include "host/render/program_config.h"
#include "host/render/ray_counter.h"
#include "host/render/renderer_program.h"
#include "host/render/scene_buffers.h"
#include "host/render/tile_drag.h"
#include "host/render/traced_drag.h"
#include "host/scene/scene.h"
#include "host/tiles/tile_grid.h"
#include "host/tiles/tile_mode.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rc {

inline constexpr TileSize kDefaultTileSize{16, 16};

struct RendererOptions {
    KernelArithmetic arithmetic = KernelArithmetic::Float;
    unsigned lanes = 0; // 0: measured (LaunchCache) where tuned, else startingLaneGuess()
    TileMode tiles = TileMode::Auto;
    TileSize tile_size = kDefaultTileSize;
    std::size_t constant_memory_limit = 0; // 0: the device's; tests simulate a small one
    std::size_t max_tile_entries = 0;      // 0: what the device allocates, up to kMaxTileEntries
    // the largest buffer the scene's arrays and BVH may take; 0: the device's
    // CL_DEVICE_MAX_MEM_ALLOC_SIZE. Tests simulate a small one.
    std::size_t max_allocation = 0;
    // where built programs are kept (the user's cache folder by default); empty: nowhere
    std::filesystem::path cache_folder = processCacheFolder();
    // with lanes 0: a launch shape just measured (--tune), used whether or not it could be kept
    std::optional<LaunchShape> measured_launch{};
    // the work-group shape asked for (launch tuning's candidates); none: as measured with the
    // lanes, else the default (workGroupShape). One the kernel cannot take gets the default.
    std::optional<GroupShape> group{};
    // the precise float kernel's extended path (chooseArithmetic), and which spheres take it
    ExtendedPath extended = ExtendedPath::None;
    ExtendedSpheres extended_spheres = ExtendedSpheres::BeyondFloat;
    EditedSphereExponent edited_exponent =
        EditedSphereExponent::AsGiven; // judging the edited sphere
    // a drag's later frames reshade the edited sphere's pixels from what its first frame kept
    // (renderChanges); false: each renders the edited sphere's tiles again (to measure the gain)
    bool reshade_drags = true;
    // the most a traced drag's slots may take (TracedDrag); 0: kMaxTracedDragBytes. Tests
    // simulate a small one.
    std::size_t traced_drag_bytes = 0;
    // AVX-512's instructions where PoCL targets them; false (or RAYCASTER_AVX512=0): the
    // portable code (host/opencl/kernel_path.h)
    bool avx512 = true;
    // shadow and reflected rays through the BVH or every sphere (host/accel/bvh.h)
    SecondaryRays secondary = SecondaryRays::Auto;
    // shadow rays towards point lights through the lights' cell lists or that query
    // (host/accel/light_lists.h)
    ShadowLists shadow_lists = ShadowLists::Auto;
};

// Where the last render()'s host time went, in ms. The camera's stages (marks, binning,
// lists) run only where the camera or size changed since the frame before: zeros otherwise.
struct FrameStages {
    double marks_ms = 0;   // which spheres take the extended path (SceneBuffers::markExtended)
    double binning_ms = 0; // the eye rays' tile lists, made on the host (host/tiles)
    double lists_ms = 0;   // the rest of EyeRayTiles::prepare: the lists' split and upload
    double kernel_ms = 0;  // the frame kernel, enqueued to finished
    double read_ms = 0;    // the frame back to the host
};

// The options that render `choice` (chooseArithmetic), judging the edited sphere by `exponent`.
RendererOptions rendererOptionsFor(const ArithmeticChoice& choice,
                                   EditedSphereExponent exponent = EditedSphereExponent::AsGiven);

class Renderer {
public:
    Renderer(const cl::Device& device, const Scene& scene, const RendererOptions& options = {});

    // The edited sphere's metalness and Phong exponent for the frames that follow; no rebuild.
    void setEditedSphereMaterial(double ksm, double ksp);

    // The eye and viewport for the frames that follow (the viewer fits the viewport to the
    // window's shape); a small buffer write and new tile lists, no rebuild.
    void setCamera(const Camera& camera);

    // Renders a width x height frame into `out` (resized as needed) and waits for it.
    void render(int width, int height, Image& out);

    // The same frame as render(), but where `out` still holds this renderer's last frame at
    // this size and only the edited sphere's material has changed since, only what that changes is
    // made again (a drag in the viewer): the tiles whose lists hold the edited sphere (TileDrag),
    // or in a traced program every work-item whose paths meet it (TracedDrag). The first such frame
    // also keeps what the edited sphere's shading has that its material does not change, and later
    // ones reshade only its pixels from that. Returns the pixels that may have changed: the whole
    // frame where it rendered everything, nothing where nothing changed.
    PixelRect renderChanges(int width, int height, Image& out);

    const ProgramConfig& config() const { return program_.config; }
    LaneSource laneSource() const { return program_.lane_source; }
    // the work-group shape asked for or measured (none: the default), and the one the last
    // frame launched with (kDriversGroup where the driver chose)
    const std::optional<GroupShape>& groupShape() const { return launch_.group(); }
    GroupShape launchedGroup() const { return launched_group_; }
    const std::filesystem::path& cacheFolder() const { return options_.cache_folder; }
    bool programFromCache() const { return program_.from_cache; } // not compiled this time
    KernelPath kernelPath() const { return program_.kernel_path; }
    // cache entries this renderer found but did not use, a line each (host/opencl/cache_entry.h)
    const std::vector<std::string>& cacheNotes() const { return program_.cache_notes; }
    const cl::Device& device() const { return device_; }
    const TilingStats& tiling() const { return tiles_.stats(); }
    // Whether the frames that follow count their rays (a tracing program's only; it costs
    // an atomic per work-item and kind), and the last frame's counts, once it is done
    // (zeros where nothing counted). The counts are render()'s: a drag's frames cast what
    // their passes need (renderChanges), not what a frame does.
    void countRays(bool count);
    RayCounts rayCounts() const;
    // spheres on the extended path in the last frame (all of them with ExtendedSpheres::Every)
    std::size_t extendedSphereCount() const;
    const FrameStages& lastFrameStages() const { return stages_; }

private:
    void prepareFrame(int width, int height, Image& out);
    void launchFrame(const PixelRect& pixels);
    PixelRect renderTracedChanges(Image& out);

    cl::Device device_;
    cl::Context context_;
    cl::CommandQueue queue_;
    RendererOptions options_;
    RendererProgram program_;
    // the frame's parts, in the order a frame uses them
    FrameKernels kernels_;
    SceneBuffers scene_;
    EyeRayTiles tiles_;
    FrameMemory memory_;
    LaunchPolicy launch_;
    RayCounter rays_;
    TileDrag drag_;
    TracedDrag traced_drag_;
    GroupShape launched_group_;
    FrameStages stages_;
    const std::uint8_t* last_frame_ = nullptr; // the frame the last render completed
    bool material_changed_ = true; // the edited sphere's material changed since that frame
    bool tiles_stale_ = true;      // the camera or size changed since the lists were made
};

} // namespace rc
