#include "host/render/renderer.h"

#include "host/errors.h"
#include "host/render/round_up.h"

#include <chrono>
#include <cmath>
#include <string>

namespace rc {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

} // namespace

RendererOptions rendererOptionsFor(const ArithmeticChoice& choice, EditedSphereExponent exponent)
{
    RendererOptions o;
    o.arithmetic = choice.arithmetic;
    o.extended = choice.extended;
    o.extended_spheres = choice.extended_spheres;
    o.edited_exponent = exponent;
    return o;
}

Renderer::Renderer(const cl::Device& device, const Scene& scene, const RendererOptions& options)
    : device_(device), context_(device), queue_(context_, device), options_(options),
      program_(buildRendererProgram(context_, device_, scene, options)), kernels_(program_.program),
      scene_(context_, device_, scene, program_.config, options.max_allocation, kernels_),
      tiles_(context_, device_, program_.config, options.tiles, options.tile_size,
             options.max_tile_entries, kernels_),
      memory_(context_, device_, program_.config.lanes),
      launch_(device_, program_.config.lanes, options.tile_size, program_.group),
      rays_(context_, program_.config.traced, kernels_),
      drag_(context_, device_, program_.config, options.reshade_drags),
      traced_drag_(context_, device_, program_.config, options.traced_drag_bytes, kernels_)
{
    const Material& edited = scene.spheres.at(scene.edited_sphere).material;
    setEditedSphereMaterial(edited.ksm, edited.ksp);
}

void Renderer::countRays(bool count)
{
    rays_.count(count, kernels_);
}

RayCounts Renderer::rayCounts() const
{
    return rays_.read(queue_);
}

std::size_t Renderer::extendedSphereCount() const
{
    return scene_.extendedCount();
}

void Renderer::setEditedSphereMaterial(double ksm, double ksp)
{
    if (!(ksm >= 0 && ksm <= 1))
        throw UsageError("ksm " + std::to_string(ksm) + "; allowed: [0, 1]");
    if (!(std::isfinite(ksp) && ksp >= 0))
        throw UsageError("ksp " + std::to_string(ksp) + "; allowed: finite and >= 0");
    if (program_.config.arithmetic == KernelArithmetic::Double) {
        // a float would lose ksp 1e-46 (to 0) or 1e39
        kernels_.set(kArgFirstKsm, ksm);
        kernels_.set(kArgFirstKsp, ksp);
    } else {
        kernels_.set(kArgFirstKsm, float(ksm));
        kernels_.set(kArgFirstKsp, float(ksp));
    }
    material_changed_ = true;
}

void Renderer::setCamera(const Camera& camera)
{
    scene_.setCamera(queue_, camera);
    tiles_stale_ = true;
    last_frame_ = nullptr;
}

// The frame's stages before the kernel: its memory where the size changed; where the
// camera or size changed, which spheres take the extended path and the eye rays' tile
// lists (split by those marks), and the tiles a drag redraws.
void Renderer::prepareFrame(int width, int height, Image& out)
{
    if (width != memory_.width() || height != memory_.height()) {
        memory_.allocate(width, height, kernels_);
        tiles_stale_ = true;
    }
    if (tiles_stale_) { // before the frame's memory, so lists that do not fit fail fast
        const Clock::time_point start = Clock::now();
        scene_.markExtended(queue_, width, height, options_.extended_spheres,
                            options_.edited_exponent, kernels_);
        stages_.marks_ms = millisecondsSince(start);
        const Clock::time_point lists_start = Clock::now();
        tiles_.prepare(scene_.scene(), width, height, scene_.extendedMarks(), kernels_);
        stages_.binning_ms = tiles_.stats().binning_ms;
        stages_.lists_ms = millisecondsSince(lists_start) - stages_.binning_ms;
        tiles_stale_ = false;
        traced_drag_.forget();
        // a traced program's drags run in its frame kernels (TracedDrag), never the tiles'
        if (tiles_.tiled() && !program_.config.traced)
            drag_.setTiles(tiles_.grid(), tiles_.editedSphereTiles(), kernels_);
    }
    if (out.width != width || out.height != height)
        out = Image(width, height);
    memory_.bind(out, kernels_);
}

// The frame's kernel on `pixels`, the frame or a traced drag's part of it (whose first
// work-item TracedDrag passes): the tile lists' where they win, else every sphere's.
void Renderer::launchFrame(const PixelRect& pixels)
{
    rays_.startFrame(queue_, std::uint64_t(memory_.width()) * std::uint64_t(memory_.height()));
    const cl::Kernel& kernel = tiles_.tiled() ? kernels_.tiles() : kernels_.allSpheres();
    const unsigned lanes = program_.config.lanes;
    const unsigned columns =
        roundUp(unsigned(pixels.x1), lanes) / lanes - unsigned(pixels.x0) / lanes;
    launched_group_ = launch_.enqueueFrame(queue_, kernel, columns, unsigned(pixels.height()));
}

void Renderer::render(int width, int height, Image& out)
{
    last_frame_ = nullptr; // until this frame is complete
    stages_ = {};
    prepareFrame(width, height, out);
    const Clock::time_point launched = Clock::now();
    launchFrame(wholeFrame(width, height));
    queue_.finish();
    stages_.kernel_ms = millisecondsSince(launched);
    const Clock::time_point finished = Clock::now();
    memory_.read(queue_, out);
    stages_.read_ms = millisecondsSince(finished);
    last_frame_ = out.rgba.data();
    material_changed_ = false;
}

PixelRect Renderer::renderChanges(int width, int height, Image& out)
{
    const bool frame_kept = width == memory_.width() && height == memory_.height() &&
                            !tiles_stale_ && last_frame_ != nullptr &&
                            last_frame_ == out.rgba.data() && out.width == width &&
                            out.height == height;
    // A traced program's drag runs in its frame kernels; the tile subset's renders eye rays
    // alone. Without reshading, a traced drag renders whole frames.
    const bool traced = program_.config.traced;
    const bool incremental = traced ? options_.reshade_drags : tiles_.tiled();
    if (!frame_kept || !incremental) {
        render(width, height, out);
        return wholeFrame(width, height);
    }
    if (!material_changed_)
        return {};
    material_changed_ = false;
    last_frame_ = nullptr; // until the changed pixels are back
    // A traced scene shows the edited sphere in reflections too, outside the tiles that list it.
    const PixelRect changed =
        traced ? renderTracedChanges(out) : drag_.render(queue_, kernels_, launch_, memory_, out);
    last_frame_ = out.rgba.data();
    return changed;
}

// A traced program's drag frame: the frame kernel in the drag's pass.
PixelRect Renderer::renderTracedChanges(Image& out)
{
    if (!traced_drag_.begin(queue_, memory_.width(), memory_.height(), memory_.rowPitch(),
                            kernels_))
        return {};
    try {
        launchFrame(traced_drag_.passPixels());
    } catch (...) {
        traced_drag_.abandon(kernels_);
        throw;
    }
    const PixelRect changed = traced_drag_.end(queue_, kernels_);
    memory_.read(queue_, out, changed);
    return changed;
}

} // namespace rc
