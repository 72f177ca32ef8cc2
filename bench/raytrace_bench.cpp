// Shadows and mirrors: the traced scenes of bench/raytrace_scenes.h against the
// plain AS4 frame, in the same run, at three sizes. Each time is one frame, kernel plus
// read-back. Counters: rays per second by kind (eye, shadow, reflected: the kernel's own
// counts of its last frame) and the error against the double reference.
//
//   POCL_AFFINITY=1 build/bench/raytrace_bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true --benchmark_format=json   (one line)
#include "bench/bench_run.h"
#include "bench/each_device.h"
#include "bench/frame_size.h"
#include "bench/image_error.h"
#include "bench/raytrace_scenes.h"
#include "bench/traced_frame_timing.h"
#include "host/opencl/device.h"
#include "host/reference/reference.h"
#include "host/render/renderer.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>

namespace rc::bench {
namespace {

const FrameSize kSizes[] = {{512, 512}, {1920, 1080}, {3840, 2160}};

struct NamedScene {
    std::string name;
    Scene scene;
    TileMode tiles = TileMode::Auto;
    KernelArithmetic arithmetic = KernelArithmetic::Float; // --precision: precise, fast, double
};

void tracedFrame(benchmark::State& state, std::shared_ptr<Renderer> renderer,
                 std::shared_ptr<const Scene> scene, FrameSize size)
{
    Image image;
    timeCountedFrames(state, *renderer, size, image);
    const ImageError e = measureError(image, renderReference(*scene, size.width, size.height));
    state.counters["max_abs_err"] = e.max_abs;
    state.counters["share_off_gt2"] = e.share_off_by_more_than_2;
    state.SetLabel("kernel path: " + kernelPathName(renderer->kernelPath()));
}

// A frame and its rays, no error measured (the tests compare the two ways bit for bit).
void secondaryFrame(benchmark::State& state, std::shared_ptr<Renderer> renderer, FrameSize size)
{
    Image image;
    timeCountedFrames(state, *renderer, size, image);
}

// The secondary rays' BVH against every sphere, each with and without the point lights'
// cell lists for shadow rays, by sphere count: the traced clutter scene at 960x540, for the
// cost rules (kBvhFromSpheres, kLightListsFromSpheres).
void registerSecondaryRays(const cl::Device& device, const std::string& device_name)
{
    constexpr unsigned kSeed = 1;
    constexpr double kReflectance = 0.3;
    const FrameSize size{960, 540};
    for (int count : {2, 4, 8, 16, 32, 100, 1000}) {
        const Scene scene = scenes::tracedClutter(count, kSeed, kReflectance);
        struct Way {
            const char* name;
            SecondaryRays secondary;
            ShadowLists lists;
        };
        for (const Way& way : {Way{"loop", SecondaryRays::AllSpheres, ShadowLists::Off},
                               Way{"loop_lists", SecondaryRays::AllSpheres, ShadowLists::On},
                               Way{"bvh", SecondaryRays::Bvh, ShadowLists::Off},
                               Way{"bvh_lists", SecondaryRays::Bvh, ShadowLists::On}}) {
            const std::string name = way.name;
            RendererOptions options;
            options.secondary = way.secondary;
            options.shadow_lists = way.lists;
            auto renderer = std::make_shared<Renderer>(device, scene, options);
            registerFrameBenchmark(
                "secondary/" + device_name + "/clutter_" + std::to_string(count) + "/" + name +
                    "/" + size.name(),
                [renderer, size](benchmark::State& st) { secondaryFrame(st, renderer, size); });
        }
    }
}

void registerScenes()
{
    const std::vector<NamedScene> scenes = {
        {"as4", as4Scene()},
        {"as4_all_spheres", as4Scene(), TileMode::Never},
        {"as4_shadows", scenes::as4Shadows()},
        {"as4_mirrors", scenes::as4Mirrors()},
        {"hall_of_mirrors", scenes::hallOfMirrors()},
        // speed against error of the other modes on the traced scenes
        {"as4_mirrors_fast", scenes::as4Mirrors(), TileMode::Auto, KernelArithmetic::FastFloat},
        {"hall_of_mirrors_fast", scenes::hallOfMirrors(), TileMode::Auto,
         KernelArithmetic::FastFloat},
        {"as4_mirrors_double", scenes::as4Mirrors(), TileMode::Auto, KernelArithmetic::Double},
        {"hall_of_mirrors_double", scenes::hallOfMirrors(), TileMode::Auto,
         KernelArithmetic::Double},
    };
    forEachDevice([&](const cl::Device& device, const std::string& device_name) {
        for (const NamedScene& named : scenes) {
            if (named.arithmetic == KernelArithmetic::Double && !deviceSupportsDouble(device))
                continue;
            RendererOptions options;
            options.tiles = named.tiles;
            options.arithmetic = named.arithmetic;
            auto renderer = std::make_shared<Renderer>(device, named.scene, options);
            auto scene = std::make_shared<const Scene>(named.scene);
            for (const FrameSize& s : kSizes)
                registerFrameBenchmark("trace/" + device_name + "/" + named.name + "/" + s.name(),
                                       [renderer, scene, s](benchmark::State& st) {
                                           tracedFrame(st, renderer, scene, s);
                                       });
        }
        auto dragged = std::make_shared<Renderer>(device, scenes::as4Mirrors());
        for (const FrameSize& s : kSizes)
            registerFrameBenchmark(
                "trace/" + device_name + "/as4_mirrors_drag/" + s.name(),
                [dragged, s](benchmark::State& st) { timeDrag(st, *dragged, s); });
        registerSecondaryRays(device, device_name);
    });
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    return rc::bench::runBenchmarks(argc, argv, rc::bench::registerScenes);
}
