// The machine's FP32 peak as an OpenCL kernel can reach it: a kernel of nothing but
// independent fused multiply-adds (8 chains of float16 per work-item, so the FMA units'
// latency is hidden), on every device found. docs/performance.md divides the raycaster's
// estimated FLOP rate by this.
//
//   build/bench/fp32_peak --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "host/opencl/device.h"
#include "host/opencl/opencl.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

namespace {

const char* const kPeakKernel = R"CL(
__kernel void fma_peak(__global float* out, int iterations)
{
    const float16 m = (float16)(0.9999999f), c = (float16)(1e-7f);
    float16 a0 = (float16)((float)get_global_id(0) * 1e-9f), a1 = a0 + 1.0f, a2 = a0 + 2.0f,
            a3 = a0 + 3.0f, a4 = a0 + 4.0f, a5 = a0 + 5.0f, a6 = a0 + 6.0f, a7 = a0 + 7.0f;
    for (int i = 0; i < iterations; ++i) {
        a0 = fma(a0, m, c); a1 = fma(a1, m, c); a2 = fma(a2, m, c); a3 = fma(a3, m, c);
        a4 = fma(a4, m, c); a5 = fma(a5, m, c); a6 = fma(a6, m, c); a7 = fma(a7, m, c);
    }
    const float16 s = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7;
    out[get_global_id(0)] = s.s0 + s.s1 + s.s2 + s.s3 + s.s4 + s.s5 + s.s6 + s.s7 + s.s8 +
                            s.s9 + s.sa + s.sb + s.sc + s.sd + s.se + s.sf;
}
)CL";

constexpr int kWorkItems = 4096;
constexpr int kIterations = 20000;
constexpr double kFlopsPerIteration = 8 * 16 * 2; // chains x lanes x (multiply + add)

struct PeakRig {
    cl::Context context;
    cl::CommandQueue queue;
    cl::Kernel kernel;
    cl::Buffer out;
    explicit PeakRig(const cl::Device& device)
        : context(device), queue(context, device),
          out(context, CL_MEM_WRITE_ONLY, sizeof(float) * kWorkItems)
    {
        cl::Program program(context, kPeakKernel);
        program.build({device});
        kernel = cl::Kernel(program, "fma_peak");
        kernel.setArg(0, out);
        kernel.setArg(1, kIterations);
    }
    void run()
    {
        queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(kWorkItems), cl::NullRange);
        queue.finish();
    }
};

void peak(benchmark::State& state, std::shared_ptr<PeakRig> rig)
{
    rig->run(); // warm-up: the work-group function's compile
    for (auto _ : state)
        rig->run();
    state.counters["GFLOP_per_s"] =
        benchmark::Counter(kWorkItems * double(kIterations) * kFlopsPerIteration * 1e-9,
                           benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

int main(int argc, char** argv)
{
    benchmark::Initialize(&argc, argv);
    const auto platforms = rc::findPlatforms();
    for (unsigned p = 0; p < platforms.size(); ++p) {
        std::vector<cl::Device> devices;
        platforms[p].getDevices(CL_DEVICE_TYPE_ALL, &devices);
        for (unsigned d = 0; d < devices.size(); ++d) {
            auto rig = std::make_shared<PeakRig>(devices[d]);
            const std::string name = "fp32_fma_peak/" +
                                     rc::deviceTypeName(devices[d].getInfo<CL_DEVICE_TYPE>()) +
                                     std::to_string(p) + "." + std::to_string(d);
            benchmark::RegisterBenchmark(name.c_str(), [rig](benchmark::State& s) { peak(s, rig); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
