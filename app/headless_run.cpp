#include "app/headless_run.h"

#include "app/render_setup.h"
#include "host/errors.h"
#include "host/image/image.h"
#include "host/image/temporary_file.h"
#include "host/message_text.h"
#include "host/render/frame_timer.h"
#include "host/render/renderer.h"

#include <filesystem>
#include <iomanip>
#include <ostream>
#include <unistd.h>

namespace rc {

namespace {

constexpr const char* kFramePrefix = "raycaster";

// The deepest of `folder` and its ancestors that exists ("" if none does).
std::filesystem::path deepestExisting(std::filesystem::path folder)
{
    std::error_code ec;
    while (!folder.empty() && !std::filesystem::exists(folder, ec)) {
        if (folder == folder.parent_path())
            return {};
        folder = folder.parent_path();
    }
    return folder;
}

// Fails before any rendering when the output cannot possibly be written.
void checkWritableFolder(const std::filesystem::path& file)
{
    const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
    const std::string cannot = "cannot write " + shownPath(file.string()) + ": ";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        const std::filesystem::path existing = deepestExisting(folder);
        if (!existing.empty() && !std::filesystem::is_directory(existing, ec))
            throw RuntimeFailure(cannot + shownPath(existing.string()) + " is not a folder");
        throw RuntimeFailure(cannot + "folder " + shownPath(folder.string()) + " does not exist");
    }
    // by making a file there: access(W_OK) passes root for folders no one can write (/proc)
    if (const auto problem = TemporaryFile::creationProblem(file))
        throw RuntimeFailure(cannot + "folder " + shownPath(folder.string()) +
                             " is not writable (" + *problem + ")");
    if (std::filesystem::is_directory(file, ec))
        throw RuntimeFailure(cannot + "it is a folder");
    const long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
    const std::size_t name_bytes = file.filename().native().size();
    if (name_max > 0 && name_bytes > std::size_t(name_max))
        throw RuntimeFailure(cannot + "its name is " + std::to_string(name_bytes) +
                             " bytes; allowed: at most " + std::to_string(name_max) +
                             " in folder " + shownPath(folder.string()));
}

// Without --output the image goes into the current folder, which the message names.
void checkWritableCurrentFolder()
{
    if (const auto problem = TemporaryFile::creationProblem(kFramePrefix))
        throw RuntimeFailure(std::string("cannot write ") + kFramePrefix +
                             "-NNNN.bmp into the current folder " +
                             shownPath(std::filesystem::current_path().string()) +
                             ": it is not writable (" + *problem + ")");
    checkFreeNumberedName(".", kFramePrefix);
}

// What the frames walked: the tile lists (and what they cost) or every sphere.
void logTiling(const TilingStats& t, std::ostream& log)
{
    log << "raycaster: ";
    if (t.tiled)
        log << "tile lists: " << t.tiles << " tiles, " << std::setprecision(3)
            << t.mean_list_per_pixel << " spheres tested per pixel, binning " << t.binning_ms
            << " ms\n";
    else
        log << "every sphere at every pixel (no tile lists)\n";
}

// "lanes: 16, work-group 16x1 (measured by --tune)", so a run says how it was launched (the
// work-group only where one was measured; else the renderer's default).
void logLanes(const Renderer& renderer, std::ostream& log)
{
    const char* source = "asked with --lanes";
    if (renderer.laneSource() == LaneSource::Measured)
        source = "measured by --tune";
    else if (renderer.laneSource() == LaneSource::Guessed)
        source = "a guess; --tune measures";
    log << "raycaster: lanes: " << renderer.config().lanes
        << (renderer.groupShape() ? ", work-group " + describe(*renderer.groupShape()) : "") << " ("
        << source << ")\n";
}

} // namespace

void runHeadless(const CommandLine& options, std::ostream& out, std::ostream& log)
{
    const RenderSetup setup = renderSetupFor(options);
    const int width = setup.width, height = setup.height;
    if (options.output) {
        imageFormatFor(*options.output); // a bad extension is a usage error, found first
        checkWritableFolder(*options.output);
    } else {
        checkWritableCurrentFolder();
    }

    const RenderDevice device = renderDeviceFor(options, setup, log);
    Renderer renderer(device.choice.device, setup.scene, device.renderer);
    logLanes(renderer, log);
    log << "raycaster: kernel path: " << kernelPathName(renderer.kernelPath()) << "\n";
    for (const std::string& note : renderer.cacheNotes())
        log << "raycaster: " << note << "\n";

    // A traced scene's rays are logged: counted in its one frame, or, where frames are
    // timed, in one frame more (counting costs an atomic per work-item and kind).
    const bool count_in_frames = renderer.config().traced && options.frames == 1;
    renderer.countRays(count_in_frames);
    Image image;
    FrameTimes times;
    for (int f = 0; f < options.frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(width, height, image);
        times.add(std::chrono::steady_clock::now() - start);
    }
    if (options.frames > 1) {
        const double ms = times.medianMilliseconds();
        const double mrays = double(width) * height / (ms * 1e3);
        log << "raycaster: " << width << "x" << height << ", " << options.frames
            << " frames, median " << std::fixed << std::setprecision(3) << ms << " ms/frame ("
            << std::setprecision(mrays < 1 ? 4 : 1) << mrays << " Mrays/s)\n"; // a slow frame not 0.0
        logTiling(renderer.tiling(), log);
    }
    if (renderer.config().traced) {
        if (!count_in_frames) { // untimed, the same image
            renderer.countRays(true);
            renderer.render(width, height, image);
        }
        const RayCounts rays = renderer.rayCounts();
        log << "raycaster: rays per frame: " << rays.eye << " eye, " << rays.shadow
            << " shadow, " << rays.reflected << " reflected\n";
    }

    std::filesystem::path written;
    if (options.output) {
        writeImage(*options.output, image);
        written = *options.output;
    } else {
        written = writeNumberedImage(".", kFramePrefix, image);
    }
    out << shownPath(written.string()) << "\n" << std::flush;
    if (!out) // a full disk, a closed pipe (SIGPIPE is ignored: app/main.cpp): say so, exit 1
        throw RuntimeFailure("standard output could not be written; the image is " +
                             shownPath(written.string()));
}

} // namespace rc
