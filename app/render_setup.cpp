#include "app/render_setup.h"

#include "host/errors.h"
#include "host/opencl/cache_folder.h"
#include "host/render/conditioning.h"
#include "host/scene/scene_file.h"

#include <iomanip>
#include <ostream>

namespace rc {

RenderSetup renderSetupFor(const CommandLine& options)
{
    RenderSetup setup;
    std::string origin = "the built-in AS4 scene";
    if (options.scene) {
        SceneFile file = loadSceneFile(*options.scene);
        setup.scene = std::move(file.scene);
        setup.width = file.width.value_or(setup.width);
        setup.height = file.height.value_or(setup.height);
        origin = options.scene->string();
    } else {
        setup.scene = as4Scene();
    }
    setup.width = options.width.value_or(setup.width);
    setup.height = options.height.value_or(setup.height);
    if (options.camera)
        setup.scene.camera = loadCameraArgument(*options.camera);

    validateScene(setup.scene, origin);
    if (options.edit) {
        const std::size_t count = setup.scene.spheres.size();
        if (std::size_t(*options.edit) > count)
            throw UsageError("--edit " + std::to_string(*options.edit) + ": " + origin + " has " +
                             std::to_string(count) + " sphere" + (count == 1 ? "" : "s") +
                             "; allowed: 1 to " + std::to_string(count));
        setup.scene.edited_sphere = std::size_t(*options.edit - 1);
    }
    // --ksm and --ksp were checked against the ranges the scene's materials have
    Material& edited = setup.scene.spheres[setup.scene.edited_sphere].material;
    edited.ksm = options.ksm.value_or(edited.ksm);
    edited.ksp = options.ksp.value_or(edited.ksp);
    return setup;
}

namespace {

void logTuning(const LaunchTuning& tuning, unsigned asked_lanes, std::ostream& log)
{
    log << "raycaster: launch tuning:" << std::fixed << std::setprecision(2);
    for (const LaunchTiming& t : tuning.lane_timings)
        log << " " << t.shape.lanes << " lanes " << t.best_ms << " ms;";
    if (!tuning.group_timings.empty())
        log << " groups at " << tuning.group_timings.front().shape.lanes << " lanes:";
    for (const LaunchTiming& t : tuning.group_timings)
        log << " " << describe(t.shape.group) << " " << t.best_ms << " ms;";
    if (tuning.retimed_frames > 0)
        log << " " << tuning.retimed_frames << " frame(s) timed again after a pause;";
    if (tuning.nothing_ran)
        log << " given up: no candidate built and ran";
    else if (!tuning.completed)
        log << " given up: paused too often";
    else
        log << " chosen " << tuning.chosen.lanes << " lanes, group "
            << describe(tuning.chosen.group) << " (guess " << tuning.guess << " lanes)";
    log << ", in " << tuning.seconds << " s"
        << (tuning.completed && !tuning.stored ? " (not kept: no usable cache folder)" : "")
        << (asked_lanes ? "; --lanes " + std::to_string(asked_lanes) + " overrides it" : "")
        << std::endl;
}

} // namespace

RenderDevice renderDeviceFor(const CommandLine& options, const RenderSetup& setup,
                             std::ostream& log, const TuningPauses& pauses)
{
    RenderDevice d{selectDevice(options.device), {}, std::nullopt};
    log << "raycaster: device: " << describeChoice(d.choice) << std::endl;
    // A headless frame renders the edited sphere's exponent as given; a drag can raise it.
    const EditedSphereExponent exponent =
        options.headless ? EditedSphereExponent::AsGiven : EditedSphereExponent::Draggable;
    const ArithmeticChoice arithmetic = chooseArithmetic(
        options.precision, setup.scene, setup.width, setup.height, exponent, d.choice.device);
    if (!arithmetic.note.empty())
        log << "raycaster: " << arithmetic.note << std::endl;
    d.renderer = rendererOptionsFor(arithmetic, exponent);
    d.renderer.lanes = options.lanes;
    d.renderer.tiles = options.tiles;
    const UsableCacheFolder cache = usableCacheFolder();
    if (options.tune_only && cache.folder.empty()) // found before the tuning's seconds, not after
        throw RuntimeFailure(
            "--tune-only keeps what it measures in the cache folder, and none can be used: " +
            (cache.reason.empty() ? std::string("neither XDG_CACHE_HOME nor HOME is set to an "
                                                "absolute path")
                                  : cache.reason));
    if (!cache.note.empty())
        log << "raycaster: " << cache.note << std::endl;
    d.renderer.cache_folder = cache.folder;
    if (options.tune) {
        d.tuning =
            tuneLaunch(d.choice.device, setup.scene, setup.width, setup.height, d.renderer, pauses);
        logTuning(*d.tuning, options.lanes, log);
        if (d.tuning->completed)
            d.renderer.measured_launch = d.tuning->chosen; // this run uses it, kept or not
    }
    return d;
}

} // namespace rc
