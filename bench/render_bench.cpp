// Speed against error: the kernel (each precision, each device) against the OpenMP + SIMD
// C++ baseline and the scalar double reference, at the sizes the viewer and users use.
// Each benchmark's time is one frame (kernel + read-back to host memory for the kernel).
// Counters: Mrays/s, and the error against the double reference.
//
//   build/bench/render_bench --benchmark_format=json --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true > docs/bench.json   (one line)
#include "bench/bench_run.h"
#include "bench/each_device.h"
#include "bench/frame_size.h"
#include "bench/image_error.h"
#include "bench/openmp_baseline.h"
#include "host/opencl/device.h"
#include "host/reference/reference.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <utility>

namespace rc::bench {
namespace {

const FrameSize kSizes[] = {{512, 512}, {1920, 1080}, {3840, 2160}};

// The double reference at each size, rendered once (it takes seconds at 4K).
const Image& referenceFor(const Scene& scene, FrameSize size)
{
    static std::map<std::pair<int, int>, Image> cache; // bench-local memo, not program state
    auto key = std::make_pair(size.width, size.height);
    auto it = cache.find(key);
    if (it == cache.end())
        it = cache.emplace(key, renderReference(scene, size.width, size.height)).first;
    return it->second;
}

void reportFrame(benchmark::State& state, FrameSize size, const Image& image, const Scene& scene)
{
    const double rays = double(size.width) * size.height;
    state.counters["Mrays_per_s"] =
        benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    const ImageError e = measureError(image, referenceFor(scene, size));
    state.counters["max_abs_err"] = e.max_abs;
    state.counters["share_off_gt1"] = e.share_off_by_more;
    state.counters["psnr_db"] = e.psnr_db;
}

void kernelFrame(benchmark::State& state, std::shared_ptr<Renderer> renderer, FrameSize size)
{
    const Scene scene = as4Scene();
    Image image;
    renderer->render(size.width, size.height, image); // warm-up: allocation, first run
    for (auto _ : state) {
        renderer->render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    reportFrame(state, size, image, scene);
    state.SetLabel("kernel path: " + kernelPathName(renderer->kernelPath()));
}

// A drag's frames: each iteration changes sphere 1's material (alternating between two
// values, as a drag does between events) and renders only what that changes
// (Renderer::renderChanges), after the drag's first frame. Kernel plus read-back; the
// viewer adds the texture upload of the changed rectangle. Counter: the changed share of
// the frame. With `idle`, that long passes between frames, as between a viewer's events.
// About what passes between two of the drag test's pointer moves (tests/viewer).
constexpr std::chrono::milliseconds kViewerIdle(25);

void dragFrame(benchmark::State& state, std::shared_ptr<Renderer> renderer, FrameSize size,
               std::chrono::milliseconds idle = std::chrono::milliseconds(0))
{
    constexpr double kKsmA = 0.3, kKsmB = 0.7, kKspA = 40, kKspB = 200, kKsmFirst = 0.5;
    Image image;
    renderer->render(size.width, size.height, image);
    renderer->setEditedSphereMaterial(kKsmFirst, kKspA);
    renderer->renderChanges(size.width, size.height, image); // the first: keeps the terms
    bool flip = false;
    PixelRect changed;
    for (auto _ : state) {
        flip = !flip;
        renderer->setEditedSphereMaterial(flip ? kKsmA : kKsmB, flip ? kKspA : kKspB);
        changed = renderer->renderChanges(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
        if (idle.count() > 0) { // as between a viewer's drag events; not timed
            state.PauseTiming();
            std::this_thread::sleep_for(idle);
            state.ResumeTiming();
        }
    }
    state.counters["changed_share"] =
        double(changed.width()) * changed.height() / (double(size.width) * size.height);
}

void openMpFrame(benchmark::State& state, FrameSize size)
{
    const Scene scene = as4Scene();
    const OpenMpBaseline baseline(scene);
    Image image;
    baseline.render(size.width, size.height, image);
    for (auto _ : state) {
        baseline.render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    reportFrame(state, size, image, scene);
}

void referenceFrame(benchmark::State& state, FrameSize size)
{
    const Scene scene = as4Scene();
    Image image;
    for (auto _ : state) {
        image = renderReference(scene, size.width, size.height);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    reportFrame(state, size, image, scene);
}

struct Variant {
    std::string name;
    RendererOptions options;
};

void registerKernels()
{
    forEachDevice([&](const cl::Device& device, const std::string& device_name) {
        // "precise" is the default (tile lists where the cost rule takes them);
        // "precise_all_spheres" is the all-spheres loop, to show what the lists buy.
        std::vector<Variant> variants{
            {"precise", {KernelArithmetic::Float, 0}},
            {"precise_all_spheres", {KernelArithmetic::Float, 0, TileMode::Never}},
            {"precise_scalar", {KernelArithmetic::Float, 1}},
            {"fast", {KernelArithmetic::FastFloat, 0}}};
        if (deviceSupportsDouble(device))
            variants.push_back({"double", {KernelArithmetic::Double, 0}});
        RendererOptions portable;
        portable.avx512 = false;
        for (std::size_t i = 0; i < variants.size(); ++i) {
            const Variant v = variants[i]; // a copy: one more variant may be appended
            auto renderer = std::make_shared<Renderer>(device, as4Scene(), v.options);
            // "precise_portable": the portable code where "precise" took AVX-512's
            // instructions (host/opencl/kernel_path.h), to time the two in one run
            if (v.name == "precise" && renderer->kernelPath() == KernelPath::Avx512)
                variants.push_back({"precise_portable", portable});
            for (const FrameSize& s : kSizes)
                registerFrameBenchmark(
                    "kernel/" + device_name + "/" + v.name + "/" + s.name(),
                    [renderer, s](benchmark::State& st) { kernelFrame(st, renderer, s); });
        }
        // "drag" reshades sphere 1's pixels; "drag_rendered" renders its tiles again;
        // "drag_after_idle" reshades with the viewer's pause between frames
        RendererOptions rendered;
        rendered.reshade_drags = false;
        const std::chrono::milliseconds none(0);
        for (const auto& [v, idle] : {std::pair{Variant{"drag", {}}, none},
                                      std::pair{Variant{"drag_rendered", rendered}, none},
                                      std::pair{Variant{"drag_after_idle", {}}, kViewerIdle}}) {
            auto dragged = std::make_shared<Renderer>(device, as4Scene(), v.options);
            for (const FrameSize& s : kSizes)
                registerFrameBenchmark(
                    "kernel/" + device_name + "/" + v.name + "/" + s.name(),
                    [dragged, s, idle](benchmark::State& st) { dragFrame(st, dragged, s, idle); });
        }
    });
}

void registerBaselines()
{
    for (const FrameSize& s : kSizes)
        registerFrameBenchmark("openmp_simd/" + s.name(),
                               [s](benchmark::State& st) { openMpFrame(st, s); });
    const FrameSize small{512, 512};
    registerFrameBenchmark("reference_double/" + small.name(),
                           [small](benchmark::State& st) { referenceFrame(st, small); });
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    return rc::bench::runBenchmarks(argc, argv, [] {
        rc::bench::registerBaselines();
        rc::bench::registerKernels();
    });
}
