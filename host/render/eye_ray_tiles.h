// The eye rays' accelerator: the tile lists of the current camera and size (host/tiles),
// on the device, and the measured cost rule that says whether they beat the all-spheres
// loop. Shadow and reflected rays leave the tiles' cones; they test every sphere.
#pragma once

#include "host/opencl/opencl.h"
#include "host/render/frame_kernels.h"
#include "host/render/program_config.h"
#include "host/scene/scene.h"
#include "host/tiles/tile_binning.h"
#include "host/tiles/tile_grid.h"
#include "host/tiles/tile_mode.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rc {

// The most list entries (8 bytes each) a frame's tile lists may hold: 512 MiB.
inline constexpr std::size_t kMaxTileEntries = std::size_t(1) << 26;

// What the last binning found, for the log and the benchmarks.
struct TilingStats {
    bool tiled = false;    // the last frame walked tile lists
    double binning_ms = 0; // host time of the last binning
    std::size_t tiles = 0;
    double mean_list_per_pixel = 0; // spheres a pixel tests, averaged (the all-spheres loop: N)
};

class EyeRayTiles {
public:
    // `max_entries`: at most this many list entries (0: what the device allocates, up to
    // kMaxTileEntries); binds empty lists to `kernels` until prepare() makes some
    EyeRayTiles(const cl::Context& context, const cl::Device& device, const ProgramConfig& config,
                TileMode mode, TileSize tile, std::size_t max_entries, FrameKernels& kernels);

    // New lists for `scene` at this size, split by `extended_marks` where the program has
    // the extended path, and bound to `kernels` where they win. Throws RuntimeFailure where
    // TileMode::Always asks for lists that do not fit.
    void prepare(const Scene& scene, int width, int height, const std::vector<bool>& extended_marks,
                 FrameKernels& kernels);

    const TilingStats& stats() const { return stats_; }
    bool tiled() const { return stats_.tiled; }
    TileSize tileSize() const { return tile_; }
    const TileGrid& grid() const { return grid_; }
    // the tiles whose lists hold the edited sphere, where tiled
    const std::vector<std::uint32_t>& editedSphereTiles() const { return edited_sphere_tiles_; }

private:
    void upload(const TileLists& lists, const std::vector<bool>& extended_marks,
                FrameKernels& kernels);
    void bind(const std::vector<std::uint32_t>& offsets, const std::vector<rc_tile_entry>& entries,
              const std::vector<std::uint32_t>& extended_offsets,
              const std::vector<rc_tile_entry>& extended_entries, FrameKernels& kernels);
    std::size_t maxEntries() const;

    cl::Context context_;
    cl::Device device_;
    ProgramConfig config_;
    TileMode mode_;
    TileSize tile_;
    std::size_t max_entries_;
    TilingStats stats_;
    TileGrid grid_;
    std::vector<std::uint32_t> edited_sphere_tiles_;
    cl::Buffer offsets_, entries_, extended_offsets_, extended_entries_;
};

} // namespace rc
