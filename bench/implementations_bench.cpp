// The AS4 frame on every OpenCL implementation registered, at every lane count and with
// the default (the starting guess, nothing tuned), and what --tune costs there. Each
// benchmark's time is one frame, kernel plus read-back. Register every implementation for
// one run with ci/bench-implementations.sh, which writes docs/implementations.json.
//
// Names: frame/<implementation>/<lanes: default|1|2|4|8|16|tuned>/<size> (tuned: the launch
//        shape a tuning at that size chose, made before the first timed frame, untimed),
//        tune/<implementation>/<size> (one tuning run each: builds from an empty program
//        cache, the drivers' own caches as they are, then 6 frames per count and shape).
#include "bench/bench_run.h"
#include "bench/frame_size.h"
#include "host/opencl/device.h"
#include "host/opencl/pocl_cache.h"
#include "host/render/launch_tuning.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>

namespace rc::bench {
namespace {

const FrameSize kSizes[] = {{512, 512}, {3840, 2160}};
const unsigned kLaneCounts[] = {0, 1, 2, 4, 8, 16};

// "pocl", "intel", "rusticl", or the platform's name.
std::string implementationName(const std::string& platform_name)
{
    if (isPoclPlatform(platform_name))
        return "pocl";
    if (platform_name.find("Intel(R) OpenCL") != std::string::npos)
        return "intel";
    if (platform_name.find("rusticl") != std::string::npos)
        return "rusticl";
    return platform_name;
}

void frame(benchmark::State& state, const std::shared_ptr<Renderer>& renderer, FrameSize size)
{
    Image image;
    renderer->render(size.width, size.height, image); // warm-up: allocation, first launch
    for (auto _ : state) {
        renderer->render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    state.counters["lanes"] = renderer->config().lanes;
}

void tune(benchmark::State& state, const cl::Device& device, FrameSize size)
{
    const auto folder = std::filesystem::temp_directory_path() /
                        ("raycaster-tune-bench-" + std::to_string(::getpid()));
    LaunchShape chosen;
    for (auto _ : state) {
        state.PauseTiming();
        std::filesystem::remove_all(folder);
        RendererOptions options;
        options.cache_folder = folder;
        state.ResumeTiming();
        chosen = tuneLaunch(device, as4Scene(), size.width, size.height, options).chosen;
    }
    std::filesystem::remove_all(folder);
    state.counters["lanes"] = chosen.lanes;
    state.SetLabel("group " + describe(chosen.group));
}

// The renderer that launches as a tuning at `size` chose: made once, on first use.
class TunedRenderer {
public:
    TunedRenderer(cl::Device device, FrameSize size) : device_(std::move(device)), size_(size) {}

    Renderer& get()
    {
        if (!renderer_) {
            const auto folder = std::filesystem::temp_directory_path() /
                                ("raycaster-tuned-bench-" + std::to_string(::getpid()));
            RendererOptions options;
            options.cache_folder = folder;
            chosen_ = tuneLaunch(device_, as4Scene(), size_.width, size_.height, options).chosen;
            std::filesystem::remove_all(folder);
            options.cache_folder.clear();
            options.measured_launch = chosen_;
            renderer_ = std::make_unique<Renderer>(device_, as4Scene(), options);
        }
        return *renderer_;
    }

    const LaunchShape& chosen() const { return chosen_; }

private:
    cl::Device device_;
    FrameSize size_;
    LaunchShape chosen_;
    std::unique_ptr<Renderer> renderer_;
};

void tunedFrame(benchmark::State& state, const std::shared_ptr<TunedRenderer>& tuned,
                FrameSize size)
{
    Renderer& renderer = tuned->get(); // before the timed loop
    Image image;
    renderer.render(size.width, size.height, image);
    for (auto _ : state) {
        renderer.render(size.width, size.height, image);
        benchmark::DoNotOptimize(image.rgba.data());
    }
    state.counters["lanes"] = renderer.config().lanes;
    state.SetLabel("group " + describe(tuned->chosen().group));
}

void registerDevice(const cl::Device& device, const std::string& implementation)
{
    for (const unsigned lanes : kLaneCounts) {
        RendererOptions options;
        options.lanes = lanes;
        options.cache_folder.clear(); // the default is the guess, whatever was tuned here
        auto renderer = std::make_shared<Renderer>(device, as4Scene(), options);
        const std::string lane_name = lanes == 0 ? "default" : std::to_string(lanes);
        for (const FrameSize& s : kSizes)
            benchmark::RegisterBenchmark(
                ("frame/" + implementation + "/" + lane_name + "/" + s.name()).c_str(),
                [renderer, s](benchmark::State& st) { frame(st, renderer, s); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
    }
    for (const FrameSize& s : kSizes) {
        auto tuned = std::make_shared<TunedRenderer>(device, s);
        benchmark::RegisterBenchmark(("frame/" + implementation + "/tuned/" + s.name()).c_str(),
                                     [tuned, s](benchmark::State& st) { tunedFrame(st, tuned, s); })
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
    const FrameSize big = kSizes[1];
    benchmark::RegisterBenchmark(("tune/" + implementation + "/" + big.name()).c_str(),
                                 [device, big](benchmark::State& st) { tune(st, device, big); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
}

void registerAll()
{
    const auto platforms = findPlatforms();
    for (const auto& platform : platforms) {
        std::vector<cl::Device> devices;
        try {
            platform.getDevices(CL_DEVICE_TYPE_ALL, &devices);
        } catch (const cl::Error&) {
            continue; // a platform with no device (rusticl without RUSTICL_ENABLE, Clover)
        }
        const std::string name = implementationName(platform.getInfo<CL_PLATFORM_NAME>());
        for (unsigned d = 0; d < devices.size(); ++d) {
            const std::string label = devices.size() == 1 ? name : name + std::to_string(d);
            try {
                registerDevice(devices[d], label);
            } catch (const std::exception& e) { // a device the kernel cannot build for
                std::cerr << "implementations_bench: skipping " << label << ": " << e.what()
                          << "\n";
            }
        }
    }
}

} // namespace
} // namespace rc::bench

int main(int argc, char** argv)
{
    return rc::bench::runBenchmarks(argc, argv, rc::bench::registerAll);
}
