#include "host/render/renderer.h"

#include "host/opencl/program.h"

#include "host/errors.h"
#include "host/render/launch_cache.h"
#include "host/render/scene_layout.h"
#include "host/tiles/tile_list_split.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace rc {

namespace {

enum FrameKernelArg : cl_uint {
    kFrameCamera,
    kFrameSpheres,
    kFrameLights,
    kFrameCameraLo,
    kFrameSpheresLo,
    kFrameLightsLo,
    kFrameExtendedSpheres,
    kFrameExtendedCount,
    kFrameSphereCount,
    kFrameFirstKsm,
    kFrameFirstKsp,
    kFrameWidth,
    kFrameHeight,
    kFrameRowPitch,
    kFramePixels,
    kFrameMirrors,   // a tracing program's only (kernels/trace.cl), as are
    kFrameRayCounts, // these
    kFrameCountRays,
};

enum TileKernelArg : cl_uint {
    kTileCamera,
    kTileSpheres,
    kTileLights,
    kTileCameraLo,
    kTileSpheresLo,
    kTileLightsLo,
    kTileOffsets,
    kTileEntries,
    kTileExtendedOffsets,
    kTileExtendedEntries,
    kTileFirstKsm,
    kTileFirstKsp,
    kTileWidth,
    kTileHeight,
    kTileRowPitch,
    kTileTileColumns,
    kTilePixels,
    kSubsetTiles, // render_tile_subset only: the tiles to render,
    kSubsetTerms, // what a drag keeps of sphere 1's pixels (kernels/drag_terms.cl),
    kSubsetSpans, // where those pixels are,
    kSubsetPass,  // and which of RC_PASS_RENDER/RECORD/RESHADE to run
};

// render_tiles' arguments after kTilePixels in a tracing program (kernels/trace.cl).
enum TracedTileKernelArg : cl_uint {
    kTileSphereCount = kTilePixels + 1, // the secondary rays test every sphere
    kTileMirrors,
    kTileRayCounts,
    kTileCountRays,
};

template <class T>
cl::Buffer readOnlyBuffer(const cl::Context& context, const std::vector<T>& items)
{
    // OpenCL has no empty buffers: an empty array (no lights of a kind, no list entries)
    // still gets one slot. A full one is copied once, by OpenCL, not first into a temporary
    // (tile lists run to hundreds of MiB).
    const T empty_slot{};
    const T* data = items.empty() ? &empty_slot : items.data();
    const std::size_t count = items.empty() ? 1 : items.size();
    return cl::Buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(T) * count,
                      const_cast<T*>(data));
}

unsigned roundUp(unsigned value, unsigned multiple)
{
    return (value + multiple - 1) / multiple * multiple;
}

constexpr unsigned kCpuGroupWidth = 8; // work-items (each RC_LANES pixels wide)
constexpr unsigned kCpuGroupHeight = 1;
constexpr unsigned kScalarGroupWidth = 16; // work-items, one pixel each
constexpr unsigned kScalarGroupHeight = 8;

// The cost rule of TileMode::Auto. A pixel's work is roughly proportional to the spheres
// it tests, and a tested sphere costs about the same in both kernels (the list walk adds
// one load and one compare: 4 to 15% measured where nothing else differs), so the lists
// win when the tests they leave, counting the early exit behind spheres that cover a
// whole tile, are at most this share of the all-spheres loop's pixels x spheres. See
// docs/performance.md for the measurement behind it.
constexpr double kTiledShareOfTests = 0.9;

// The most memory a drag's recorded terms may take (kernels/drag_terms.cl): 256 MiB, what
// every pixel of a 3840x2160 frame needs with five lights (eight floats each). Beyond it (or
// the device's largest allocation) a drag renders sphere 1's tiles again each frame instead.
constexpr std::size_t kMaxDragTermBytes = std::size_t(256) << 20;

} // namespace

RendererOptions rendererOptionsFor(const ArithmeticChoice& choice, FirstSphereExponent first)
{
    RendererOptions o;
    o.arithmetic = choice.arithmetic;
    o.extended = choice.extended;
    o.extended_spheres = choice.extended_spheres;
    o.first_exponent = first;
    return o;
}

Renderer::Renderer(const cl::Device& device, const Scene& scene, const RendererOptions& options)
    : device_(device), context_(device), queue_(context_, device), options_(options), scene_(scene)
{
    validateTileSize(options.tile_size);
    config_ = configureProgram(scene, device,
                               {options.arithmetic, options.lanes, options.constant_memory_limit,
                                options.extended, options.tile_size, options.avx512});
    std::string launch_note;
    if (options.lanes == 0) {
        const auto measured = options.measured_launch
                                  ? options.measured_launch
                                  : LaunchCache(options.cache_folder)
                                        .shape(LaunchCache::keyFor(device, config_), &launch_note);
        lane_source_ = measured ? LaneSource::Measured : LaneSource::Guessed;
        if (measured) {
            config_.lanes = measured->lanes;
            group_ = measured->group;
        }
    }
    if (options.group)
        group_ = options.group;
    BuiltProgram built =
        buildProgram(context_, device_, buildOptions(config_), ProgramCache(options.cache_folder));
    program_ = std::move(built.program);
    program_from_cache_ = built.from_cache;
    kernel_path_ = kernelPathOf(program_);
    for (const std::string& note : {launch_note, built.cache_note})
        if (!note.empty())
            cache_notes_.push_back(note);
    frame_kernel_ = cl::Kernel(program_, RC_KERNEL_NAME);
    tile_kernel_ = cl::Kernel(program_, RC_TILE_KERNEL_NAME);
    subset_kernel_ = cl::Kernel(program_, RC_TILE_SUBSET_KERNEL_NAME);

    if (config_.arithmetic == KernelArithmetic::Double)
        uploadScene<double>();
    else
        uploadScene<float>();
    setSceneArg(kFrameCamera, kTileCamera, camera_);
    setSceneArg(kFrameSpheres, kTileSpheres, spheres_);
    setSceneArg(kFrameLights, kTileLights, lights_);
    uploadRemainders();
    frame_kernel_.setArg(kFrameSphereCount, cl_uint(scene.spheres.size()));
    setFirstSphereMaterial(scene.spheres.front().material.ksm, scene.spheres.front().material.ksp);
}

void Renderer::countRays(bool count)
{
    count_rays_ = count;
    if (config_.traced) {
        frame_kernel_.setArg(kFrameCountRays, cl_uint(count ? 1 : 0));
        tile_kernel_.setArg(kTileCountRays, cl_uint(count ? 1 : 0));
    }
}

RayCounts Renderer::rayCounts() const
{
    if (!config_.traced || !count_rays_ || width_ == 0)
        return {};
    cl_uint counts[RC_RAY_KINDS] = {};
    queue_.enqueueReadBuffer(ray_counts_, CL_TRUE, 0, sizeof(counts), counts);
    return {counts[RC_RAY_KIND_EYE], counts[RC_RAY_KIND_SHADOW], counts[RC_RAY_KIND_REFLECTED]};
}

void Renderer::setFirstSphereMaterial(double ksm, double ksp)
{
    if (!(ksm >= 0 && ksm <= 1))
        throw UsageError("ksm " + std::to_string(ksm) + "; allowed: [0, 1]");
    if (!(std::isfinite(ksp) && ksp >= 0))
        throw UsageError("ksp " + std::to_string(ksp) + "; allowed: finite and >= 0");
    if (config_.arithmetic == KernelArithmetic::Double)
        setFirstSphereArgs(ksm, ksp); // a float would lose ksp 1e-46 (to 0) or 1e39
    else
        setFirstSphereArgs(float(ksm), float(ksp));
    material_changed_ = true;
}

template <class Real> void Renderer::setFirstSphereArgs(Real ksm, Real ksp)
{
    frame_kernel_.setArg(kFrameFirstKsm, ksm);
    frame_kernel_.setArg(kFrameFirstKsp, ksp);
    setTiledArg(kTileFirstKsm, ksm);
    setTiledArg(kTileFirstKsp, ksp);
}

template <class Real> void Renderer::uploadScene()
{
    DeviceScene<Real> laid_out = layOutScene<Real>(scene_);
    const std::size_t sphere_bytes = sizeof(laid_out.spheres[0]) * laid_out.spheres.size();
    if (sphere_bytes > device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>())
        throw RuntimeFailure("the scene's " + std::to_string(laid_out.spheres.size()) +
                             " spheres need " + std::to_string(sphere_bytes >> 20) +
                             " MiB, more than this device allocates at once");
    camera_ = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(laid_out.camera),
                         &laid_out.camera);
    spheres_ = readOnlyBuffer(context_, laid_out.spheres);
    lights_ = readOnlyBuffer(context_, laid_out.lights);
    if (config_.traced) {
        mirrors_ = readOnlyBuffer(context_, laid_out.mirrors);
        frame_kernel_.setArg(kFrameMirrors, mirrors_);
        cl_uint zeros[RC_RAY_KINDS] = {};
        ray_counts_ =
            cl::Buffer(context_, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, sizeof(zeros), zeros);
        frame_kernel_.setArg(kFrameRayCounts, ray_counts_);
        frame_kernel_.setArg(kFrameCountRays, cl_uint(0));
        tile_kernel_.setArg(kTileSphereCount, cl_uint(scene_.spheres.size()));
        tile_kernel_.setArg(kTileMirrors, mirrors_);
        tile_kernel_.setArg(kTileRayCounts, ray_counts_);
        tile_kernel_.setArg(kTileCountRays, cl_uint(0));
    }
}

// The extended path's inputs, no sphere marked yet: the marks follow per camera and size
// (markExtendedSpheres).
void Renderer::uploadRemainders()
{
    const SceneRemainders lo = layOutRemainders(scene_, {});
    camera_lo_ = cl::Buffer(context_, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(lo.camera),
                            const_cast<rc_camera_lo*>(&lo.camera));
    spheres_lo_ = readOnlyBuffer(context_, lo.spheres);
    lights_lo_ = readOnlyBuffer(context_, lo.lights);
    setSceneArg(kFrameCameraLo, kTileCameraLo, camera_lo_);
    setSceneArg(kFrameSpheresLo, kTileSpheresLo, spheres_lo_);
    setSceneArg(kFrameLightsLo, kTileLightsLo, lights_lo_);
    setExtendedList({});
}

// The all-spheres kernel's list of the spheres on the extended path.
void Renderer::setExtendedList(const std::vector<std::uint32_t>& spheres)
{
    extended_spheres_ = readOnlyBuffer(context_, spheres);
    frame_kernel_.setArg(kFrameExtendedSpheres, extended_spheres_);
    frame_kernel_.setArg(kFrameExtendedCount, cl_uint(spheres.size()));
}

// Which spheres take the extended path at this camera and size: those beyond float, or
// all of them.
void Renderer::markExtendedSpheres()
{
    if (config_.extended == ExtendedPath::None)
        return;
    extended_marks_ = options_.extended_spheres == ExtendedSpheres::Every
                          ? std::vector<bool>(scene_.spheres.size(), true)
                          : spheresBeyondFloat(scene_, width_, height_, options_.first_exponent);
    const SceneRemainders lo = layOutRemainders(scene_, extended_marks_);
    queue_.enqueueWriteBuffer(spheres_lo_, CL_TRUE, 0, sizeof(rc_sphere_lo) * lo.spheres.size(),
                              lo.spheres.data());
    std::vector<std::uint32_t> marked;
    for (std::size_t k = 0; k < extended_marks_.size(); ++k)
        if (extended_marks_[k])
            marked.push_back(std::uint32_t(k));
    setExtendedList(marked);
}

// The lists, in two parts where the program has the extended path.
void Renderer::uploadTileLists(const TileLists& lists)
{
    if (config_.extended == ExtendedPath::None) {
        tile_offsets_ = readOnlyBuffer(context_, lists.offsets);
        tile_entries_ = readOnlyBuffer(context_, lists.entries);
        extended_offsets_ = readOnlyBuffer(context_, std::vector<std::uint32_t>{});
        extended_entries_ = readOnlyBuffer(context_, std::vector<rc_tile_entry>{});
    } else {
        const SplitTileLists split = splitByPath(lists, extended_marks_);
        tile_offsets_ = readOnlyBuffer(context_, split.offsets);
        tile_entries_ = readOnlyBuffer(context_, split.entries);
        extended_offsets_ = readOnlyBuffer(context_, split.extended_offsets);
        extended_entries_ = readOnlyBuffer(context_, split.extended_entries);
    }
    setTiledArg(kTileOffsets, tile_offsets_);
    setTiledArg(kTileEntries, tile_entries_);
    setTiledArg(kTileExtendedOffsets, extended_offsets_);
    setTiledArg(kTileExtendedEntries, extended_entries_);
}

std::size_t Renderer::extendedSphereCount() const
{
    return std::size_t(std::count(extended_marks_.begin(), extended_marks_.end(), true));
}

void Renderer::uploadCamera()
{
    auto write = [this](const auto& camera) {
        queue_.enqueueWriteBuffer(camera_, CL_TRUE, 0, sizeof(camera), &camera);
    };
    if (config_.arithmetic == KernelArithmetic::Double)
        write(layOutCamera<double>(scene_));
    else
        write(layOutCamera<float>(scene_));
    const rc_camera_lo lo = layOutCameraRemainders(scene_);
    queue_.enqueueWriteBuffer(camera_lo_, CL_TRUE, 0, sizeof(lo), &lo);
}

void Renderer::setCamera(const Camera& camera)
{
    scene_.camera = camera;
    uploadCamera();
    tiles_stale_ = true;
    last_frame_ = nullptr;
}

std::size_t Renderer::maxTileEntries() const
{
    const std::size_t by_device =
        std::size_t(device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>()) / sizeof(rc_tile_entry);
    std::size_t limit = std::min(
        {kMaxTileEntries, by_device, std::size_t(std::numeric_limits<std::uint32_t>::max())});
    if (options_.max_tile_entries)
        limit = std::min(limit, options_.max_tile_entries);
    return limit;
}

// New lists for the current camera and size, and the choice of kernel for them.
void Renderer::prepareTiles()
{
    tiles_stale_ = false;
    tiling_ = {};
    // In a tracing program the lists serve the eye rays; shadow and reflected rays leave
    // the tiles' cones and test every sphere (a world-space accelerator is the next step).
    if (options_.tiles == TileMode::Never)
        return;
    const TileGrid grid(width_, height_, options_.tile_size);
    const auto start = std::chrono::steady_clock::now();
    const double pixels = double(width_) * double(height_);
    // the lists win with at most this many sphere tests (pixels x spheres tested)
    const double winning_tests = kTiledShareOfTests * pixels * double(scene_.spheres.size());
    TileLists lists;
    try {
        // the early-exit estimate only where the lists alone do not already win
        lists = binSpheres(scene_, grid, binningToleranceFor(config_.arithmetic), maxTileEntries(),
                           std::uint64_t(winning_tests));
    } catch (const RuntimeFailure&) {
        if (options_.tiles == TileMode::Always)
            throw;
        return; // Auto: lists that do not fit cannot beat the all-spheres loop either
    }
    tiling_.binning_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    tiling_.tiles = grid.tileCount();
    tiling_.mean_list_per_pixel = double(lists.pixel_sphere_pairs) / pixels;
    tiling_.tiled =
        options_.tiles == TileMode::Always || double(lists.pixel_sphere_tests) <= winning_tests;
    if (!tiling_.tiled)
        return;
    uploadTileLists(lists);
    setTiledArg(kTileTileColumns, cl_uint(grid.columns));
    noteChangedTiles(grid, lists.first_sphere_tiles);
}

// One of the scene's buffers, for all three kernels (its index differs between them).
void Renderer::setSceneArg(cl_uint frame_index, cl_uint tiled_index, const cl::Buffer& buffer)
{
    frame_kernel_.setArg(frame_index, buffer);
    setTiledArg(tiled_index, buffer);
}

template <class Value> void Renderer::setTiledArg(cl_uint index, const Value& value)
{
    tile_kernel_.setArg(index, value);
    subset_kernel_.setArg(index, value);
}

// The tiles a drag redraws, the one rectangle that holds them, and room for what it keeps.
void Renderer::noteChangedTiles(const TileGrid& grid, const std::vector<std::uint32_t>& tiles)
{
    drag_tiles_ = {grid, tiles, config_.lanes};
    changed_tiles_ = readOnlyBuffer(context_, tiles);
    subset_kernel_.setArg(kSubsetTiles, changed_tiles_);
    changed_rect_ = drag_tiles_.rectangle();
    allocateDragTerms();
}

// Room for what a drag keeps of every pixel of the changed tiles, where it fits.
void Renderer::allocateDragTerms()
{
    const std::size_t real_bytes =
        config_.arithmetic == KernelArithmetic::Double ? sizeof(double) : sizeof(float);
    const std::size_t terms = RC_DRAG_TERM_COUNT(config_.directional_count + config_.point_count);
    const std::size_t items = drag_tiles_.workItemCount();
    const std::size_t bytes = items * config_.lanes * terms * real_bytes;
    const std::size_t limit =
        std::min<std::size_t>(kMaxDragTermBytes, device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>());
    drag_terms_ready_ = false;
    drag_terms_fit_ = options_.reshade_drags && bytes > 0 && bytes <= limit;
    drag_terms_ = cl::Buffer(context_, CL_MEM_READ_WRITE, drag_terms_fit_ ? bytes : real_bytes);
    const std::size_t span_bytes = sizeof(cl_int) * TileSubset::kSpanEntries;
    drag_spans_ =
        cl::Buffer(context_, CL_MEM_READ_WRITE, span_bytes * (drag_terms_fit_ ? items : 1));
    subset_kernel_.setArg(kSubsetTerms, drag_terms_);
    subset_kernel_.setArg(kSubsetSpans, drag_spans_);
}

// Once the record pass is done: the pixels where sphere 1 is nearest, as one rectangle.
PixelRect Renderer::readFirstSphereRect()
{
    std::vector<std::int32_t> spans(TileSubset::kSpanEntries * drag_tiles_.workItemCount());
    queue_.enqueueReadBuffer(drag_spans_, CL_TRUE, 0, sizeof(cl_int) * spans.size(), spans.data());
    return drag_tiles_.rectangleOfSpans(spans);
}

void Renderer::setFrameArgs(int width, int height)
{
    frame_kernel_.setArg(kFrameWidth, cl_uint(width));
    frame_kernel_.setArg(kFrameHeight, cl_uint(height));
    frame_kernel_.setArg(kFrameRowPitch, cl_uint(row_pitch_));
    setTiledArg(kTileWidth, cl_uint(width));
    setTiledArg(kTileHeight, cl_uint(height));
    setTiledArg(kTileRowPitch, cl_uint(row_pitch_));
}

void Renderer::setPixelsArg()
{
    frame_kernel_.setArg(kFramePixels, pixels_);
    setTiledArg(kTilePixels, pixels_);
}

void Renderer::allocateFor(int width, int height)
{
    const unsigned pitch = roundUp(unsigned(width), config_.lanes);
    const std::size_t bytes = std::size_t(pitch) * std::size_t(height) * kBytesPerPixel;
    const auto max_alloc = device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
    if (bytes > max_alloc)
        throw RuntimeFailure("a " + std::to_string(width) + "x" + std::to_string(height) +
                             " frame needs " + std::to_string(bytes >> 20) +
                             " MiB, more than this device allocates at once (" +
                             std::to_string(max_alloc >> 20) + " MiB)");
    width_ = width;
    height_ = height;
    row_pitch_ = pitch;
    bound_frame_ = nullptr;
    // Rows padded to the lanes cannot be the frame's own: render into the device's memory.
    // read and written: a drag's reshading keeps the pixels where sphere 1 is not nearest
    pixels_ =
        pitch == unsigned(width) ? cl::Buffer() : cl::Buffer(context_, CL_MEM_READ_WRITE, bytes);
    setFrameArgs(width, height);
    if (pixels_())
        setPixelsArg();
    tiles_stale_ = true;
}

// Where the device's rows are the frame's rows, the kernel writes into the frame's own
// memory through a CL_MEM_USE_HOST_PTR buffer, and reading back is a map: no copy on a
// CPU device (the frame is page-aligned for that), the same transfer as a read on a GPU.
void Renderer::bindFrame(Image& out)
{
    if (bound_frame_ == out.rgba.data())
        return;
    pixels_ = cl::Buffer(context_, CL_MEM_READ_WRITE | CL_MEM_USE_HOST_PTR, out.rgba.size(),
                         out.rgba.data());
    setPixelsArg();
    bound_frame_ = out.rgba.data();
}

void Renderer::readBound(Image& out)
{
    const std::size_t bytes = out.rgba.size();
    void* mapped = queue_.enqueueMapBuffer(pixels_, CL_TRUE, CL_MAP_READ, 0, bytes);
    if (mapped != out.rgba.data()) // allowed by the specification, not seen on PoCL
        std::memcpy(out.rgba.data(), mapped, bytes);
    queue_.enqueueUnmapMemObject(pixels_, mapped);
    queue_.finish();
}

void Renderer::readPadded(Image& out)
{
    readPaddedRect(out, {0, 0, out.width, out.height});
}

// The rows [y0, y1), columns [x0, x1) of the device's padded frame into `out`.
void Renderer::readPaddedRect(Image& out, const PixelRect& rect)
{
    const std::size_t row_bytes = std::size_t(out.width) * kBytesPerPixel;
    const std::array<cl::size_type, 3> origin{std::size_t(rect.x0) * kBytesPerPixel,
                                              cl::size_type(rect.y0), 0};
    const std::array<cl::size_type, 3> region{std::size_t(rect.width()) * kBytesPerPixel,
                                              cl::size_type(rect.height()), 1};
    queue_.enqueueReadBufferRect(pixels_, CL_TRUE, origin, origin, region,
                                 std::size_t(row_pitch_) * kBytesPerPixel, 0, row_bytes, 0,
                                 out.rgba.data());
}

// The launch shape: the one asked for or measured (RendererOptions::group) where the kernel
// can take it, else the default. On a CPU device (lanes > 1) the default work-group is
// fixed, so that PoCL compiles one work-group function for every image size (about 150 ms
// each time it meets a new local size; a resizing window would pay it per size) and the
// global size is padded to it; the kernel skips work-items past the image. Measured at
// 512x512 and 3840x2160, 8x1 is as fast as PoCL's own choice. Scalar work-items (GPUs) get
// 16x8 groups, which lie inside one tile of the default 16x16, so a group walks one list;
// either shape only where the kernel's CL_KERNEL_WORK_GROUP_SIZE allows it, else the
// driver's choice.
cl::NDRange Renderer::workGroupShape(const cl::Kernel& kernel) const
{
    const std::size_t most = kernel.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device_);
    if (group_ && group_->byDriver())
        return cl::NullRange;
    if (group_ && groupFits(*group_, most))
        return cl::NDRange(group_->width, group_->height);
    if (config_.lanes > 1)
        return most >= kCpuGroupWidth * kCpuGroupHeight
                   ? cl::NDRange(kCpuGroupWidth, kCpuGroupHeight)
                   : cl::NullRange;
    const TileSize tile = options_.tile_size;
    const bool inside_tiles =
        tile.width % kScalarGroupWidth == 0 && tile.height % kScalarGroupHeight == 0;
    return inside_tiles && most >= kScalarGroupWidth * kScalarGroupHeight
               ? cl::NDRange(kScalarGroupWidth, kScalarGroupHeight)
               : cl::NullRange;
}

// Within the kernel's `most` work-items and the device's largest size in each dimension.
bool Renderer::groupFits(GroupShape shape, std::size_t most) const
{
    const auto sides = device_.getInfo<CL_DEVICE_MAX_WORK_ITEM_SIZES>();
    return shape.workItems() <= most && sides.size() >= 2 && shape.width <= sides[0] &&
           shape.height <= sides[1];
}

void Renderer::enqueueFrame(unsigned height)
{
    // Each counted frame counts its own rays. Zeroed by a write: Oclgrind does not take a
    // fill as initialising the buffer.
    if (config_.traced && count_rays_) {
        static const cl_uint kZeros[RC_RAY_KINDS] = {};
        queue_.enqueueWriteBuffer(ray_counts_, CL_FALSE, 0, sizeof(kZeros), kZeros);
    }
    const cl::Kernel& kernel = tiling_.tiled ? tile_kernel_ : frame_kernel_;
    const unsigned columns = row_pitch_ / config_.lanes;
    std::optional<cl::NDRange>& group = tiling_.tiled ? tile_group_ : frame_group_;
    if (!group) // asked of the driver once, on the kernel's first launch
        group = workGroupShape(kernel);
    const cl::NDRange& local = *group;
    launched_group_ = local.dimensions() == 0 ? kDriversGroup
                                              : GroupShape{unsigned(local[0]), unsigned(local[1])};
    if (local.dimensions() == 0) {
        queue_.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(columns, height),
                                    cl::NullRange);
        return;
    }
    const cl::NDRange global(roundUp(columns, unsigned(local[0])),
                             roundUp(height, unsigned(local[1])));
    queue_.enqueueNDRangeKernel(kernel, cl::NullRange, global, local);
}

void Renderer::render(int width, int height, Image& out)
{
    last_frame_ = nullptr; // until this frame is complete
    if (width != width_ || height != height_)
        allocateFor(width, height);
    if (tiles_stale_) {        // before the frame's memory, so lists that do not fit fail fast
        markExtendedSpheres(); // the lists split by these marks
        prepareTiles();
    }
    if (out.width != width || out.height != height)
        out = Image(width, height);
    const bool in_place = row_pitch_ == unsigned(width);
    if (in_place)
        bindFrame(out);

    enqueueFrame(unsigned(height));
    if (in_place)
        readBound(out);
    else
        readPadded(out);
    last_frame_ = out.rgba.data();
    material_changed_ = false;
}

// The subset kernel's groups: inside one tile, about as many work-items as the frame
// kernels' groups, one shape for every image size (see workGroupShape).
cl::NDRange Renderer::subsetGroupShape() const
{
    const TileSize tile = options_.tile_size;
    const unsigned across = unsigned(tile.width) / config_.lanes; // work-items per tile row
    const unsigned wanted = group_ && !group_->byDriver() ? group_->workItems()
                            : config_.lanes > 1           ? kCpuGroupWidth * kCpuGroupHeight
                                                          : kScalarGroupWidth * kScalarGroupHeight;
    unsigned rows = std::max(1u, std::min(unsigned(tile.height), wanted / across));
    while (unsigned(tile.height) % rows != 0)
        --rows;
    const std::size_t most = subset_kernel_.getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(device_);
    return across * rows <= most ? cl::NDRange(across, rows, 1) : cl::NDRange(cl::NullRange);
}

// The subset kernel's launch: one slice of the global size per changed tile.
void Renderer::enqueueChangedTiles(cl_uint pass)
{
    subset_kernel_.setArg(kSubsetPass, pass);
    const TileSize tile = options_.tile_size;
    const cl::NDRange global(unsigned(tile.width) / config_.lanes, unsigned(tile.height),
                             cl::size_type(drag_tiles_.tiles.size()));
    if (!subset_group_)
        subset_group_ = subsetGroupShape();
    queue_.enqueueNDRangeKernel(subset_kernel_, cl::NullRange, global, *subset_group_);
}

PixelRect Renderer::renderChanges(int width, int height, Image& out)
{
    const bool frame_kept = width == width_ && height == height_ && !tiles_stale_ &&
                            last_frame_ != nullptr && last_frame_ == out.rgba.data() &&
                            out.width == width && out.height == height;
    // A traced scene shows sphere 1 in reflections too, outside the tiles that list it:
    // its drags render whole frames.
    if (!frame_kept || !tiling_.tiled || config_.traced) {
        render(width, height, out);
        return {0, 0, width, height};
    }
    if (!material_changed_)
        return {};
    material_changed_ = false;
    if (drag_tiles_.tiles.empty() || (drag_terms_ready_ && first_sphere_rect_.empty()))
        return {};         // sphere 1 is nowhere nearest
    last_frame_ = nullptr; // until the changed tiles are back
    // the drag's first frame keeps what the later ones reshade from, where it fits
    const cl_uint pass = drag_terms_ready_ ? RC_PASS_RESHADE
                         : drag_terms_fit_ ? RC_PASS_RECORD
                                           : RC_PASS_RENDER;
    enqueueChangedTiles(pass);
    if (pass == RC_PASS_RECORD)
        first_sphere_rect_ = readFirstSphereRect();
    // pixels other than sphere 1's come out as they were
    const PixelRect changed = pass == RC_PASS_RENDER ? changed_rect_ : first_sphere_rect_;
    if (row_pitch_ == unsigned(width))
        readBound(out);
    else if (!changed.empty())
        readPaddedRect(out, changed);
    else
        queue_.finish();
    drag_terms_ready_ = drag_terms_fit_;
    last_frame_ = out.rgba.data();
    return changed;
}

} // namespace rc
