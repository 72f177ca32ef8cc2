// The interactive window: the kernel's frame on screen, right-drag edits a sphere's material
// (a left click picks which), the left and middle buttons, the wheel and the arrow keys move
// the camera, s saves.
//
// One loop iteration: wait for events (GLFW runs the callbacks, which only record what
// happened in ViewerInput), then render at most one frame for everything that came in, show it,
// and save it if asked. So a burst of cursor motion costs one kernel run, not one per event.
// While the camera moves, a view too slow for the move budget shows previews, and its exact
// frame once the camera rests (viewer/move_preview.h).
#include "viewer/viewer.h"

#include "app/render_setup.h"
#include "host/errors.h"
#include "host/image/image.h"
#include "host/opencl/device.h"
#include "host/render/frame_timer.h"
#include "host/render/launch_cache.h"
#include "host/render/view_precision.h"
#include "host/scene/camera_motion.h"
#include "viewer/background_tuning.h"
#include "viewer/fitted_renderer.h"
#include "viewer/frame_saving.h"
#include "viewer/glfw_window.h"
#include "viewer/move_preview.h"
#include "viewer/texture_presenter.h"
#include "viewer/viewer_input.h"
#include "viewer/window_title.h"

#include <chrono>
#include <functional>
#include <future>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>

namespace rc {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTailPercentile = 99; // of the drag frames logged at exit
// This program, for the background tuning to run again with --tune-only.
constexpr const char* kThisProgram = "/proc/self/exe";

// A renderer for the scene as the window has it now (its edited sphere and the values
// earlier drags left on others), with the given options.
using RendererMaker =
    std::function<std::unique_ptr<FittedRenderer>(const Scene&, const RendererOptions&)>;

double millisecondsBetween(Clock::time_point from, Clock::time_point to)
{
    return std::chrono::duration<double, std::milli>(to - from).count();
}

MaterialValues editedSphereMaterial(const Scene& scene)
{
    const Material& m = scene.spheres.at(scene.edited_sphere).material;
    return {m.ksm, m.ksp};
}

// What the loop owns besides the window: the frame, what it showed, and the timings it logs.
class ViewerLoop {
public:
    ViewerLoop(Window& window, std::unique_ptr<FittedRenderer> renderer, RendererMaker remake,
               RendererOptions renderer_options, const Scene& scene, Size reference,
               ViewerInput& input, const CommandLine& options, std::string device_name,
               Clock::time_point started, std::ostream& out, std::ostream& log)
        : window_(window), renderer_(std::move(renderer)), remake_(std::move(remake)),
          renderer_options_(std::move(renderer_options)), original_(scene), scene_(scene),
          view_(scene), reference_(reference), input_(input), options_(options),
          device_name_(std::move(device_name)), started_(started), out_(out), log_(log)
    {
    }

    void run()
    {
        step(); // the first frame, before any event
        startTuningIfWanted();
        while (!window_.shouldClose()) {
            if (tuning_ || remaking_.valid())
                glfwWaitEventsTimeout(kTuningPollSeconds);
            else if (preview_shown_) // the exact frame follows once the camera rests
                glfwWaitEventsTimeout(kRestSeconds);
            else
                glfwWaitEvents();
            step();
            tendTuning();
        }
        tuning_.reset(); // ends a tuning still running: nothing of it is kept
        logDragLatency();
        logDragFrames();
        logCameraFrames();
    }

private:
    void step()
    {
        const Size size = window_.framebufferSize();
        takeMaterialChange();
        takePick(size);
        const bool moved = takeCameraChange();
        const bool resized = frame_for_ != size;
        if ((moved || resized) && !size.empty())
            coverTheView(size);
        if ((stale_ || resized) && !size.empty())
            renderFrame(size, resized, moved && !resized ? move_preview_.divisor() : 1);
        else if (preview_shown_ && cameraRests() && !size.empty())
            renderFrame(size, false, 1);
        if (shown_ != frames_ || input_.needs_redraw)
            present(size);
        saveRequested(size);
    }

    bool cameraRests() const
    {
        return std::chrono::duration<double>(Clock::now() - last_move_at_).count() >= kRestSeconds;
    }

    void startTuningIfWanted()
    {
        if (!wantsBackgroundTuning(options_, renderer_->renderer()))
            return;
        try {
            tuning_.emplace(kThisProgram, options_, log_);
        } catch (const RuntimeFailure& e) { // the window works on without it
            log_ << "raycaster: no background tuning: " << e.what() << std::endl;
        }
    }

    // Resumes the tuning when the window is idle; once it has ended, launches as it chose:
    // the renderer is made again on a worker thread, as at the start, and taken outside a
    // drag.
    void tendTuning()
    {
        if (tuning_)
            if (const std::optional<ProcessExit> exit = tuning_->tend(last_frame_at_)) {
                tuning_.reset();
                if (exit->status == 0)
                    remakeIfTunedDifferently();
            }
        if (remaking_.valid() && !input_.drag.dragging() && !input_.camera.dragging() &&
            remaking_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
            takeRemadeRenderer();
    }

    void remakeIfTunedDifferently()
    {
        const Renderer& now = renderer_->renderer();
        const std::optional<LaunchShape> tuned =
            LaunchCache(now.cacheFolder()).shape(LaunchCache::keyFor(now.device(), now.config()));
        if (!tuned || (tuned->lanes == now.config().lanes && tuned->group == now.groupShape())) {
            log_ << "raycaster: keeping " << describeLaunch(now) << std::endl;
            return;
        }
        const Size size = frame_for_;
        remade_after_picks_ = picks_;
        remaking_ = std::async(
            std::launch::async, [this, size, scene = scene_, options = renderer_options_] {
                std::unique_ptr<FittedRenderer> remade =
                    remake_(scene, options); // lanes 0: the cache's
                if (!size.empty()) {
                    Image warm_up; // its first launch at this size compiles on some drivers
                    remade->render(size, warm_up);
                }
                return remade;
            });
    }

    void takeRemadeRenderer()
    {
        try {
            std::unique_ptr<FittedRenderer> remade = remaking_.get();
            if (remade_after_picks_ != picks_) { // made for the sphere edited before a pick
                remakeIfTunedDifferently();      // again, for the scene as it is now
                return;
            }
            remade->setEditedSphereMaterial(input_.drag.values());
            remade->setCamera(input_.camera.camera());
            renderer_ = std::move(remade);
            // built for the options of its start: the view may have moved on since
            coverTheView(frame_for_.empty() ? reference_ : frame_for_);
            stale_ = true; // the next frame is the new renderer's, whole
            log_ << "raycaster: now launching " << describeLaunch(renderer_->renderer())
                 << " (measured in the background)" << std::endl;
        } catch (const std::exception& e) { // the window works on as it was
            log_ << "raycaster: keeping " << describeLaunch(renderer_->renderer())
                 << ": the tuned renderer failed: " << e.what() << std::endl;
        }
    }

    static std::string describeLaunch(const Renderer& r)
    {
        return std::to_string(r.config().lanes) + " lanes, work-group " + describe(r.groupShape());
    }

    void takeMaterialChange()
    {
        if (!input_.material_changed)
            return;
        renderer_->setEditedSphereMaterial(input_.drag.values());
        input_.material_changed = false;
        if (input_.changed_at && !change_in_flight_)
            change_in_flight_ = input_.changed_at;
        input_.changed_at.reset();
        stale_ = true;
        drag_frame_due_ = true;
    }

    // A click on a sphere makes it the edited one: the one edited until then keeps the
    // values its drag left, and the renderer is made again, since its kernels are built for
    // the edited sphere (RC_EDITED_SPHERE). Not during a drag, which goes on as it began.
    void takePick(Size size)
    {
        const std::optional<std::size_t> picked = std::exchange(input_.picked_sphere, std::nullopt);
        if (!picked || *picked == scene_.edited_sphere || input_.drag.dragging())
            return;
        Scene next = scene_;
        Material& was = next.spheres[next.edited_sphere].material;
        was.ksm = input_.drag.values().ksm;
        was.ksp = input_.drag.values().ksp;
        next.edited_sphere = *picked;
        try { // the renderer takes the edited sphere's values from the scene
            std::unique_ptr<FittedRenderer> remade = remake_(next, renderer_options_);
            remade->setCamera(input_.camera.camera());
            renderer_ = std::move(remade);
        } catch (const std::exception& e) { // the window works on as it was
            log_ << "raycaster: still editing sphere " << scene_.edited_sphere + 1 << ": "
                 << e.what() << std::endl;
            return;
        }
        scene_ = std::move(next);
        ++picks_;
        const Camera seen = view_.camera;
        view_ = scene_;
        view_.camera = seen;
        input_.drag = MaterialDrag(editedSphereMaterial(scene_));
        stale_ = true;
        log_ << "raycaster: editing sphere " << scene_.edited_sphere + 1 << std::endl;
        if (!size.empty())
            coverTheView(size); // its exponent may take more precision than the last one's
    }

    // A camera move renders a whole frame (new tile lists and precision marks).
    // Returns whether the camera moved.
    bool takeCameraChange()
    {
        if (!input_.camera_changed)
            return false;
        renderer_->setCamera(input_.camera.camera());
        input_.camera_changed = false;
        stale_ = true;
        camera_frame_due_ = true;
        last_move_at_ = Clock::now();
        return true;
    }

    // The precise mode's arithmetic depends on the view and the size (spheres large on
    // screen far from the origin leave float's reach): a view at `size` that the renderer's
    // does not cover gets a renderer built for it before its frame. Other modes are the
    // user's choice.
    void coverTheView(Size size)
    {
        if (options_.precision != Precision::Precise)
            return;
        view_.camera = renderer_->cameraFor(size);
        try {
            const std::optional<ArithmeticChoice> need =
                precisionTheViewLacks(renderer_->renderer(), view_, size.width, size.height,
                                      EditedSphereExponent::Draggable);
            if (!need)
                return;
            const RendererOptions options = withArithmetic(renderer_options_, *need);
            log_ << "raycaster: this view needs more than the program has: " << need->note
                 << std::endl;
            std::unique_ptr<FittedRenderer> remade = remake_(scene_, options);
            remade->setEditedSphereMaterial(input_.drag.values());
            remade->setCamera(input_.camera.camera());
            renderer_ = std::move(remade);
            renderer_options_ = options;
        } catch (const std::exception& e) { // the window works on as it was
            log_ << "raycaster: this view keeps the program it has: " << e.what() << std::endl;
        }
    }

    // Kernel plus upload, what the title reports, for a window of `size`: at size over
    // `divisor` for a moving frame's preview, else exact.
    void renderFrame(Size size, bool resized, int divisor)
    {
        if (tuning_)
            tuning_->pauseForFrame();
        const bool preview = divisor > 1;
        const Clock::time_point start = Clock::now();
        const PixelRect changed =
            renderer_->renderChanges(preview ? previewSize(size, divisor) : size, image_);
        const Clock::time_point rendered = Clock::now();
        presenter_.upload(image_, changed);
        const Clock::time_point end = Clock::now();
        last_frame_at_ = end;
        last_frame_ms_ = millisecondsBetween(start, end);
        if (drag_frame_due_ && !resized) {
            drag_frames_.add(end - start);
            drag_kernels_.add(rendered - start);
            drag_uploads_.add(end - rendered);
        }
        if (camera_frame_due_ && !resized)
            (preview ? preview_frames_ : camera_frames_).add(end - start);
        if (preview) {
            move_preview_.previewTook(last_frame_ms_, divisor);
            preview_divisor_ = divisor;
        } else if (!drag_frame_due_) { // a drag's frames re-shade a part only
            move_preview_.wholeFrameTook(last_frame_ms_);
        }
        frame_for_ = size;
        preview_shown_ = preview;
        drag_frame_due_ = false;
        camera_frame_due_ = false;
        stale_ = false;
        ++frames_;
        window_.setTitle(windowTitle(device_name_, last_frame_ms_, scene_.edited_sphere + 1,
                                     input_.drag.values(), divisor));
    }

    void present(Size size)
    {
        presenter_.draw(size);
        window_.swapBuffers();
        input_.needs_redraw = false;
        const Clock::time_point now = Clock::now();
        if (shown_ == 0 && frames_ > 0)
            log_ << "raycaster: first frame after " << std::fixed << std::setprecision(0)
                 << millisecondsBetween(started_, now) << " ms" << std::endl;
        if (change_in_flight_ && frames_ != shown_) {
            drag_to_frame_.add(now - *change_in_flight_);
            change_in_flight_.reset();
        }
        shown_ = frames_;
    }

    void saveRequested(Size size)
    {
        if (image_.rgba.empty())
            return; // nothing rendered yet (a minimised window): keep the request
        if (input_.saves_requested > 0 && preview_shown_ && !size.empty()) {
            renderFrame(size, false, 1); // a save is the exact frame
            present(size);
        }
        for (; input_.saves_requested > 0; --input_.saves_requested)
            if (saveFrame(image_, out_, log_))
                logSave();
    }

    // The exact values of a saved frame, for --headless to repeat; and the spheres earlier
    // drags left changed, which one --edit cannot give (a scene file can).
    void logSave() const
    {
        log_ << "raycaster: saved at --edit " << scene_.edited_sphere + 1 << " --ksm "
             << std::setprecision(17) << input_.drag.values().ksm << " --ksp "
             << input_.drag.values().ksp << " --width " << image_.width << " --height "
             << image_.height << " --camera '"
             << cameraJson(renderer_->cameraFor({image_.width, image_.height})) << "'" << std::endl;
        for (std::size_t k = 0; k < scene_.spheres.size(); ++k) {
            const Material& now = scene_.spheres[k].material;
            const Material& was = original_.spheres[k].material;
            if (k != scene_.edited_sphere && (now.ksm != was.ksm || now.ksp != was.ksp))
                log_ << "raycaster: and sphere " << k + 1 << " at ksm " << now.ksm << " ksp "
                     << now.ksp << ", from an earlier drag" << std::endl;
        }
    }

    // Frames that showed a drag's change (not a resize): kernel plus upload, as the title.
    void logDragFrames() const
    {
        if (drag_frames_.count() == 0)
            return;
        log_ << "raycaster: drag frames: " << drag_frames_.count() << ", median " << std::fixed
             << std::setprecision(2) << drag_frames_.medianMilliseconds() << " ms, 99th percentile "
             << drag_frames_.percentileMilliseconds(kTailPercentile)
             << " ms (kernel plus upload); medians: kernel " << drag_kernels_.medianMilliseconds()
             << " ms, upload " << drag_uploads_.medianMilliseconds() << " ms" << std::endl;
    }

    void logCameraFrames() const
    {
        if (camera_frames_.count() > 0)
            log_ << "raycaster: camera frames: " << camera_frames_.count() << ", median "
                 << std::fixed << std::setprecision(2) << camera_frames_.medianMilliseconds()
                 << " ms (kernel plus upload)" << std::endl;
        if (preview_frames_.count() > 0)
            log_ << "raycaster: moving previews: " << preview_frames_.count() << ", median "
                 << std::fixed << std::setprecision(2) << preview_frames_.medianMilliseconds()
                 << " ms, the last at 1/" << preview_divisor_ << " of the width and height"
                 << std::endl;
    }

    void logDragLatency() const
    {
        if (drag_to_frame_.count() == 0)
            return;
        log_ << "raycaster: drag-to-frame median " << std::fixed << std::setprecision(2)
             << drag_to_frame_.medianMilliseconds() << " ms over " << drag_to_frame_.count()
             << " updates" << std::endl;
    }

    Window& window_;
    std::unique_ptr<FittedRenderer> renderer_;
    RendererMaker remake_; // the renderer again, as the options and the launch cache say now
    RendererOptions renderer_options_; // the current renderer's
    const Scene& original_;            // as the scene file and the command line gave it
    Scene scene_; // as edited: the edited sphere, and the values drags left on others
    Scene view_;  // scene_ at the current view, for its precision: copied once, not per move
    Size reference_;
    ViewerInput& input_;
    const CommandLine& options_;
    TexturePresenter presenter_; // needs the window's context, made current before
    std::string device_name_;
    Clock::time_point started_;
    std::ostream& out_;
    std::ostream& log_;

    Image image_;
    bool stale_ = true;   // the frame does not show the current material yet
    unsigned frames_ = 0; // frames rendered
    unsigned shown_ = 0;  // frames_ when the window was last drawn
    double last_frame_ms_ = 0;
    std::optional<Clock::time_point> change_in_flight_; // oldest drag change not on screen yet
    FrameTimes drag_to_frame_;
    bool drag_frame_due_ = false; // the next frame shows a material change
    FrameTimes drag_frames_;
    FrameTimes drag_kernels_, drag_uploads_; // the two parts of each drag frame
    bool camera_frame_due_ = false;          // the next frame shows a camera move
    FrameTimes camera_frames_;               // exact frames that showed a camera move
    FrameTimes preview_frames_;              // moving frames rendered as previews
    Size frame_for_;                         // the window's size the last frame is for
    bool preview_shown_ = false;             // the last frame is a moving frame's preview
    int preview_divisor_ = 1;                // the last preview's
    MovePreview move_preview_{options_.move_budget_ms};
    Clock::time_point last_move_at_;         // the last camera move taken
    std::optional<BackgroundTuning> tuning_; // while one runs
    Clock::time_point last_frame_at_;        // when the last frame was on its way to the screen
    // the renderer made again after a tuning, until taken (its destructor waits for it),
    // and how many picks there had been when it started: one made before the last pick is
    // for another edited sphere and other materials, and is made again
    std::future<std::unique_ptr<FittedRenderer>> remaking_;
    unsigned remade_after_picks_ = 0;
    unsigned picks_ = 0; // edited spheres picked by a click so far
};

} // namespace

void runViewer(const CommandLine& options, std::ostream& out, std::ostream& log)
{
    const Clock::time_point started = Clock::now();
    const RenderSetup setup = renderSetupFor(options);
    const Scene& scene = setup.scene;
    const RenderDevice device = renderDeviceFor(options, setup, log);
    const DeviceChoice& choice = device.choice;
    const std::string device_name = choice.device.getInfo<CL_DEVICE_NAME>();

    // The program build (and, on a CPU device, the compile of its work-group function at
    // the first run) takes most of a cold start; it runs on a worker thread while this
    // one opens the window and sets up GL.
    const Size reference{setup.width, setup.height};
    const RendererMaker make = [&](const Scene& edited, const RendererOptions& renderer_options) {
        return std::make_unique<FittedRenderer>(choice.device, edited, renderer_options, reference);
    };
    auto building = std::async(std::launch::async, [&] {
        std::unique_ptr<FittedRenderer> renderer = make(scene, device.renderer);
        Image warm_up;
        renderer->render(reference, warm_up);
        return renderer;
    });
    GlfwLibrary glfw;
    Window window(glfw, reference, startingWindowTitle(device_name));
    ViewerInput input(editedSphereMaterial(scene), scene, reference);
    attachInput(window.handle(), input);

    ViewerLoop(window, building.get(), make, device.renderer, scene, reference, input, options,
               device_name, started, out, log)
        .run();
}

} // namespace rc
