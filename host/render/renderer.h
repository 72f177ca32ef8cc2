// Runs the frame kernel: one program per scene structure and device, buffers and tile
// lists per camera and image size, and per frame only sphere 1's ksm/ksp and the output.
#pragma once

#include "host/image/image.h"
#include "host/opencl/cache_folder.h"
#include "host/opencl/device.h"
#include "host/opencl/kernel_path.h"
#include "host/opencl/opencl.h"
#include "host/render/program_config.h"
#include "host/render/conditioning.h"
#include "host/render/launch_shape.h"
#include "host/render/pixel_rect.h"
#include "host/scene/scene.h"
#include "host/tiles/tile_binning.h"
#include "host/tiles/tile_grid.h"
#include "host/tiles/tile_mode.h"
#include "host/render/tile_subset.h"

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
    FirstSphereExponent first_exponent = FirstSphereExponent::AsGiven; // judging sphere 1
    // a drag's later frames reshade sphere 1's pixels from what its first frame kept
    // (renderChanges); false: each renders sphere 1's tiles again (to measure the gain)
    bool reshade_drags = true;
    // AVX-512's instructions where PoCL targets them; false (or RAYCASTER_AVX512=0): the
    // portable code (host/opencl/kernel_path.h)
    bool avx512 = true;
};

// The options that render `choice` (chooseArithmetic), judging sphere 1 by `first`.
RendererOptions rendererOptionsFor(const ArithmeticChoice& choice,
                                   FirstSphereExponent first = FirstSphereExponent::AsGiven);

// The most list entries (8 bytes each) a frame's tile lists may hold: 512 MiB.
inline constexpr std::size_t kMaxTileEntries = std::size_t(1) << 26;

// What the last binning found, for the log and the benchmarks.
struct TilingStats {
    bool tiled = false;    // the last frame walked tile lists
    double binning_ms = 0; // host time of the last binning
    std::size_t tiles = 0;
    double mean_list_per_pixel = 0; // spheres a pixel tests, averaged (the all-spheres loop: N)
};

// The rays of a tracing program's last frame, by kind (all zero for a program that does
// not trace: it casts eye rays only, one per pixel).
struct RayCounts {
    std::uint64_t eye = 0, shadow = 0, reflected = 0;
};

// Where the lane count of a renderer came from.
enum class LaneSource {
    Asked,    // RendererOptions::lanes
    Measured, // the launch cache: lane tuning timed it on this device
    Guessed,  // startingLaneGuess(), nothing measured yet
};

class Renderer {
public:
    Renderer(const cl::Device& device, const Scene& scene, const RendererOptions& options = {});

    // Sphere 1's metalness and Phong exponent for the frames that follow; no rebuild.
    void setFirstSphereMaterial(double ksm, double ksp);

    // The eye and viewport for the frames that follow (the viewer fits the viewport to the
    // window's shape); a small buffer write and new tile lists, no rebuild.
    void setCamera(const Camera& camera);

    // Renders a width x height frame into `out` (resized as needed) and waits for it.
    void render(int width, int height, Image& out);

    // The same frame as render(), but where `out` still holds this renderer's last frame at
    // this size and only sphere 1's material has changed since, the kernel reruns over just
    // the tiles whose lists hold sphere 1, and every other pixel is left as it is (a drag in
    // the viewer). The first such frame also keeps what sphere 1's shading has that its
    // material does not change, and later ones reshade only its pixels from that. Returns the
    // pixels that may have changed: the whole frame where it rendered everything, nothing where
    // nothing changed.
    PixelRect renderChanges(int width, int height, Image& out);

    const ProgramConfig& config() const { return config_; }
    LaneSource laneSource() const { return lane_source_; }
    // the work-group shape asked for or measured (none: the default), and the one the last
    // frame launched with (kDriversGroup where the driver chose)
    const std::optional<GroupShape>& groupShape() const { return group_; }
    GroupShape launchedGroup() const { return launched_group_; }
    const std::filesystem::path& cacheFolder() const { return options_.cache_folder; }
    bool programFromCache() const { return program_from_cache_; } // not compiled this time
    KernelPath kernelPath() const { return kernel_path_; }
    // cache entries this renderer found but did not use, a line each (host/opencl/cache_entry.h)
    const std::vector<std::string>& cacheNotes() const { return cache_notes_; }
    const cl::Device& device() const { return device_; }
    const TilingStats& tiling() const { return tiling_; }
    // Whether the frames that follow count their rays (a tracing program's only; it costs
    // an atomic per work-item and kind), and the last frame's counts, once it is done
    // (zeros where nothing counted).
    void countRays(bool count);
    RayCounts rayCounts() const;
    // spheres on the extended path in the last frame (all of them with ExtendedSpheres::Every)
    std::size_t extendedSphereCount() const;

private:
    void allocateFor(int width, int height);
    void bindFrame(Image& out);
    void readBound(Image& out);
    void readPadded(Image& out);
    void enqueueFrame(unsigned height);
    void enqueueChangedTiles(cl_uint pass);
    void allocateDragTerms();
    PixelRect readFirstSphereRect();
    void readPaddedRect(Image& out, const PixelRect& rect);
    void noteChangedTiles(const TileGrid& grid, const std::vector<std::uint32_t>& tiles);
    template <class Value> void setTiledArg(cl_uint index, const Value& value);
    void setSceneArg(cl_uint frame_index, cl_uint tiled_index, const cl::Buffer& buffer);
    template <class Real> void setFirstSphereArgs(Real ksm, Real ksp); // the kernels' real_t
    cl::NDRange workGroupShape(const cl::Kernel& kernel) const;
    bool groupFits(GroupShape shape, std::size_t most) const;
    cl::NDRange subsetGroupShape() const;
    void setFrameArgs(int width, int height);
    void setPixelsArg();
    void prepareTiles();
    std::size_t maxTileEntries() const;

    cl::Device device_;
    cl::Context context_;
    cl::CommandQueue queue_;
    RendererOptions options_;
    ProgramConfig config_;
    LaneSource lane_source_ = LaneSource::Asked;
    std::optional<GroupShape> group_;
    GroupShape launched_group_;
    bool program_from_cache_ = false;
    cl::Program program_;
    KernelPath kernel_path_ = KernelPath::Portable;
    std::vector<std::string> cache_notes_;
    cl::Kernel frame_kernel_;  // every sphere
    cl::Kernel tile_kernel_;   // the tile lists
    cl::Kernel subset_kernel_; // the tile lists, over the tiles named in changed_tiles_
    // their work-group shapes, asked of the driver on each kernel's first launch only (asking
    // at construction, for kernels that may never run, made LeakSanitizer's exit-time
    // tracer crash in the cold-cache sanitizer run)
    std::optional<cl::NDRange> frame_group_, tile_group_, subset_group_;
    template <class Real> void uploadScene();
    void uploadRemainders();
    void setExtendedList(const std::vector<std::uint32_t>& spheres);
    void markExtendedSpheres();
    void uploadTileLists(const TileLists& lists);
    void uploadCamera();

    Scene scene_; // as given, with the camera setCamera last set
    cl::Buffer camera_, spheres_, lights_;
    cl::Buffer mirrors_;    // each sphere's kr, for a tracing program (kernels/trace.cl)
    cl::Buffer ray_counts_; // and the rays its last frame cast, RC_RAY_KINDS counts
    bool count_rays_ = false;
    cl::Buffer camera_lo_, spheres_lo_, lights_lo_; // the extended path's (SceneRemainders)
    std::vector<bool> extended_marks_; // the spheres on the extended path, this camera and size
    cl::Buffer extended_spheres_;      // their indices, for the all-spheres kernel
    cl::Buffer extended_offsets_, extended_entries_; // the tile lists' extended part
    cl::Buffer tile_offsets_, tile_entries_;
    TileSubset drag_tiles_;         // the tiles that list sphere 1
    cl::Buffer changed_tiles_;      // the same, for the subset kernel
    PixelRect changed_rect_;        // the pixels of those tiles, as one rectangle
    cl::Buffer drag_terms_;         // what a drag keeps of their pixels (kernels/drag_terms.cl)
    cl::Buffer drag_spans_;         // and where sphere 1 is nearest among them
    PixelRect first_sphere_rect_;   // those pixels, as one rectangle, once recorded
    bool drag_terms_fit_ = false;   // within kMaxDragTermBytes, so a drag records them
    bool drag_terms_ready_ = false; // recorded for this camera and size
    const std::uint8_t* last_frame_ = nullptr; // the frame the last render completed
    bool material_changed_ = true;             // sphere 1's material changed since that frame
    bool tiles_stale_ = true; // the camera or size changed since the lists were made
    TilingStats tiling_;
    cl::Buffer pixels_; // the device's own, or a CL_MEM_USE_HOST_PTR over bound_frame_
    const std::uint8_t* bound_frame_ = nullptr;
    int width_ = 0, height_ = 0;
    unsigned row_pitch_ = 0; // pixels per row in the device buffer, a multiple of the lanes
};

} // namespace rc
