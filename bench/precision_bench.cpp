// Speed against error per scene: every precision mode on the AS4 scene, two hard
// cases, the 1,000-sphere clutter scene and a sphereflake, on whichever device the
// loader's order gives (run it once per implementation with OCL_ICD_VENDORS). Each
// benchmark is one frame (kernel + read-back) at 960x540, and the clutter scene also at
// 1920x1080; the error is the share of pixels more than 2/255 off
// the double reference, measured on the last frame.
// Names: precision/<scene>/<mode>/WxH. Modes:
//   precise         the default: float, the spheres beyond float on the device's
//                   extended path (fp64 on a CPU with fp64, else float-float)
//   precise_ff      the same with the float-float path (where the default is fp64)
//   float           float alone, no extended path: what per-sphere precision saves
//   fast            --precision fast
//   float_float     every sphere on the float-float path (--precision float-float)
//   double          fp64 throughout (--precision double), where the device has it
// Counters: ms_per_frame is the benchmark's own time; share_off_gt2, max_abs_err,
// extended_spheres (spheres on the extended path in the last frame).
//
//   build/bench/precision_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true --benchmark_format=json > precision.json
#include "bench/bench_run.h"
#include "bench/frame_size.h"
#include "bench/image_error.h"
#include "bench/lazy_scene.h"
#include "bench/scene_generators.h"
#include "host/opencl/device.h"
#include "host/reference/reference.h"
#include "host/render/conditioning.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"
#include "host/scene/scene_file.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace rc::bench {
namespace {

constexpr FrameSize kPanelSize{960, 540};
constexpr FrameSize kTargetSize{1920, 1080};
constexpr unsigned kClutterSeed = 7; // many_spheres_bench's clutter scene
constexpr int kSphereflakeLevel = 3;

// The double reference, rendered on every core (it is the slow part of this benchmark).
Image parallelReference(const Scene& scene, FrameSize size)
{
    Image out(size.width, size.height);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < threads; ++t)
        workers.emplace_back([&, t] {
            for (int j = int(t); j < size.height; j += int(threads))
                for (int i = 0; i < size.width; ++i)
                    writeReferencePixel(scene, i, j, out);
        });
    for (auto& w : workers)
        w.join();
    return out;
}

// A scene and its references, made on first use.
class PanelScene : public LazyScene {
public:
    using LazyScene::LazyScene;

    const Image& reference(FrameSize size)
    {
        auto it = references_.find(size.name());
        if (it == references_.end())
            it = references_.emplace(size.name(), parallelReference(scene(), size)).first;
        return it->second;
    }

private:
    std::map<std::string, Image> references_;
};

Scene hardScene(const std::string& name)
{
    return loadSceneFile(std::string(RAYCASTER_SOURCE_DIR "/tests/scenes/") + name + ".json").scene;
}

// How each mode is built for a scene, size and device (nullopt: not on this device).
using ModeOptions =
    std::function<std::optional<RendererOptions>(const Scene&, FrameSize, const cl::Device&)>;

std::optional<RendererOptions> chosen(Precision p, const Scene& scene, FrameSize size,
                                      const cl::Device& device)
{
    try {
        return rendererOptionsFor(chooseArithmetic(p, scene, size.width, size.height,
                                                   EditedSphereExponent::AsGiven, device));
    } catch (const std::exception&) {
        return std::nullopt; // double without fp64, a range only fp64 holds
    }
}

const std::vector<std::pair<std::string, ModeOptions>>& modes()
{
    static const std::vector<std::pair<std::string, ModeOptions>> all{
        {"precise", [](const Scene& s, FrameSize z,
                       const cl::Device& d) { return chosen(Precision::Precise, s, z, d); }},
        {"precise_ff",
         [](const Scene& s, FrameSize z, const cl::Device& d) -> std::optional<RendererOptions> {
             auto o = chosen(Precision::Precise, s, z, d);
             if (!o || o->extended != ExtendedPath::Fp64)
                 return std::nullopt; // the default is float-float already, or has no path
             o->extended = ExtendedPath::FloatFloat;
             return o;
         }},
        {"float",
         [](const Scene&, FrameSize, const cl::Device&) {
             return std::optional<RendererOptions>(RendererOptions{});
         }},
        {"fast", [](const Scene& s, FrameSize z,
                    const cl::Device& d) { return chosen(Precision::Fast, s, z, d); }},
        {"float_float", [](const Scene& s, FrameSize z,
                           const cl::Device& d) { return chosen(Precision::FloatFloat, s, z, d); }},
        {"double", [](const Scene& s, FrameSize z, const cl::Device& d) {
             return chosen(Precision::Double, s, z, d);
         }}};
    return all;
}

void frame(benchmark::State& state, PanelScene& panel, const RendererOptions& options,
           const cl::Device& device, FrameSize size)
{
    Renderer renderer(device, panel.scene(), options);
    Image image;
    renderer.render(size.width, size.height, image); // warm-up: build, lists, allocation
    for (auto _ : state) {
        renderer.render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    const ImageError e = measureError(image, panel.reference(size));
    state.counters["share_off_gt2"] = e.share_off_by_more_than_2;
    state.counters["max_abs_err"] = e.max_abs;
    state.counters["extended_spheres"] = double(renderer.extendedSphereCount());
}

void registerAll()
{
    static const DeviceChoice choice = selectDevice(DeviceRequest{});
    static std::vector<std::unique_ptr<PanelScene>> panels;
    panels.push_back(std::make_unique<PanelScene>("as4", [] { return as4Scene(); }));
    for (const char* name : {"far_sphere_1e5_oblique", "huge_sphere_eye_grazing"})
        panels.push_back(std::make_unique<PanelScene>(name, [name] { return hardScene(name); }));
    panels.push_back(std::make_unique<PanelScene>(
        "clutter_1000", [] { return scenes::clutter(1000, kClutterSeed); }));
    panels.push_back(std::make_unique<PanelScene>(
        "sphereflake_3", [] { return scenes::sphereflake(kSphereflakeLevel); }));
    for (auto& panel : panels) {
        std::vector<FrameSize> sizes{kPanelSize};
        if (panel->name() == "clutter_1000")
            sizes.push_back(kTargetSize);
        for (const FrameSize size : sizes)
            for (const auto& [mode, options_for] : modes()) {
                const auto options = options_for(panel->scene(), size, choice.device);
                if (!options)
                    continue;
                PanelScene* p = panel.get();
                benchmark::RegisterBenchmark(
                    ("precision/" + p->name() + "/" + mode + "/" + size.name()).c_str(),
                    [p, o = *options, size](benchmark::State& st) {
                        frame(st, *p, o, choice.device, size);
                    })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
    }
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    return rc::bench::runBenchmarks(argc, argv, rc::bench::registerAll);
}
