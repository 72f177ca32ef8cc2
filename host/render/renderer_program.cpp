#include "host/render/renderer_program.h"

#include "host/opencl/program.h"
#include "host/render/launch_cache.h"
#include "host/render/renderer.h"

namespace rc {

RendererProgram buildRendererProgram(const cl::Context& context, const cl::Device& device,
                                     const Scene& scene, const RendererOptions& options)
{
    validateTileSize(options.tile_size);
    RendererProgram p;
    p.config =
        configureProgram(scene, device,
                         {options.arithmetic, options.lanes, options.constant_memory_limit,
                          options.extended, options.tile_size, options.avx512, options.secondary,
                          options.shadow_lists});
    std::string launch_note;
    if (options.lanes == 0) {
        const auto measured = options.measured_launch
                                  ? options.measured_launch
                                  : LaunchCache(options.cache_folder)
                                        .shape(LaunchCache::keyFor(device, p.config), &launch_note);
        p.lane_source = measured ? LaneSource::Measured : LaneSource::Guessed;
        if (measured) {
            p.config.lanes = measured->lanes;
            p.group = measured->group;
        }
    }
    if (options.group)
        p.group = options.group;
    BuiltProgram built =
        buildProgram(context, device, buildOptions(p.config), ProgramCache(options.cache_folder));
    p.program = std::move(built.program);
    p.from_cache = built.from_cache;
    p.kernel_path = kernelPathOf(p.program);
    for (const std::string& note : {launch_note, built.cache_note})
        if (!note.empty())
            p.cache_notes.push_back(note);
    return p;
}

} // namespace rc
