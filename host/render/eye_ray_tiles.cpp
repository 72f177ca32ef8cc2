#include "host/render/eye_ray_tiles.h"

#include "host/errors.h"
#include "host/opencl/read_only_buffer.h"
#include "host/tiles/tile_list_split.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace rc {

namespace {

// The cost rule of TileMode::Auto. A pixel's work is roughly proportional to the spheres
// it tests, and a tested sphere costs about the same in both kernels (the list walk adds
// one load and one compare), so the lists win when the tests they leave, counting the
// early exit behind spheres that cover a whole tile, are at most this share of the
// all-spheres loop's pixels x spheres (docs/design.md, *Tile lists and the cost rule*;
// docs/performance.md, *Many spheres*, has the measurement behind it).
constexpr double kTiledShareOfTests = 0.9;

} // namespace

EyeRayTiles::EyeRayTiles(const cl::Context& context, const cl::Device& device,
                         const ProgramConfig& config, TileMode mode, TileSize tile,
                         std::size_t max_entries, FrameKernels& kernels)
    : context_(context), device_(device), config_(config), mode_(mode), tile_(tile),
      max_entries_(max_entries)
{
    // every entry kernel takes the lists as arguments, before any are made too
    bind({}, {}, {}, {}, kernels);
    kernels.set(kArgTileColumns, cl_uint(0));
}

std::size_t EyeRayTiles::maxEntries() const
{
    const std::size_t by_device =
        std::size_t(device_.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>()) / sizeof(rc_tile_entry);
    std::size_t limit = std::min(
        {kMaxTileEntries, by_device, std::size_t(std::numeric_limits<std::uint32_t>::max())});
    if (max_entries_)
        limit = std::min(limit, max_entries_);
    return limit;
}

void EyeRayTiles::prepare(const Scene& scene, int width, int height,
                          const std::vector<bool>& extended_marks, FrameKernels& kernels)
{
    stats_ = {};
    edited_sphere_tiles_.clear();
    if (mode_ == TileMode::Never)
        return;
    grid_ = TileGrid(width, height, tile_);
    const auto start = std::chrono::steady_clock::now();
    const double pixels = double(width) * double(height);
    // the lists win with at most this many sphere tests (pixels x spheres tested)
    const double winning_tests = kTiledShareOfTests * pixels * double(scene.spheres.size());
    TileLists lists;
    try {
        // the early-exit estimate only where the lists alone do not already win
        lists = binSpheres(scene, grid_, binningToleranceFor(config_.arithmetic), maxEntries(),
                           std::uint64_t(winning_tests));
    } catch (const RuntimeFailure&) {
        if (mode_ == TileMode::Always)
            throw;
        return; // Auto: lists that do not fit cannot beat the all-spheres loop either
    }
    stats_.binning_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_.tiles = grid_.tileCount();
    stats_.mean_list_per_pixel = double(lists.pixel_sphere_pairs) / pixels;
    stats_.tiled = mode_ == TileMode::Always || double(lists.pixel_sphere_tests) <= winning_tests;
    if (!stats_.tiled)
        return;
    upload(lists, extended_marks, kernels);
    kernels.set(kArgTileColumns, cl_uint(grid_.columns));
    edited_sphere_tiles_ = std::move(lists.edited_sphere_tiles);
}

// The lists, in two parts where the program has the extended path.
void EyeRayTiles::upload(const TileLists& lists, const std::vector<bool>& extended_marks,
                         FrameKernels& kernels)
{
    if (config_.extended == ExtendedPath::None) {
        bind(lists.offsets, lists.entries, {}, {}, kernels);
        return;
    }
    const SplitTileLists split = splitByPath(lists, extended_marks);
    bind(split.offsets, split.entries, split.extended_offsets, split.extended_entries, kernels);
}

void EyeRayTiles::bind(const std::vector<std::uint32_t>& offsets,
                       const std::vector<rc_tile_entry>& entries,
                       const std::vector<std::uint32_t>& extended_offsets,
                       const std::vector<rc_tile_entry>& extended_entries, FrameKernels& kernels)
{
    offsets_ = readOnlyBuffer(context_, offsets);
    entries_ = readOnlyBuffer(context_, entries);
    extended_offsets_ = readOnlyBuffer(context_, extended_offsets);
    extended_entries_ = readOnlyBuffer(context_, extended_entries);
    kernels.set(kArgTileOffsets, offsets_);
    kernels.set(kArgTileEntries, entries_);
    kernels.set(kArgExtendedOffsets, extended_offsets_);
    kernels.set(kArgExtendedEntries, extended_entries_);
}

} // namespace rc
