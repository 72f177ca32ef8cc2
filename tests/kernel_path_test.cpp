// The AVX-512 switch and the kernel path: RAYCASTER_AVX512's values, the build option it
// becomes, which path each device's program took, and that the two paths really are two:
// on a CPU with AVX-512 the 4K AS4 frame differs between them in the last bit of a few
// pixels (docs/performance.md, *CPUs and kernel code paths*), so a switch that did nothing
// would fail here.
#include "environment_of.h"
#include "host/errors.h"
#include "host/opencl/kernel_path.h"
#include "host/render/program_config.h"
#include "host/render/renderer.h"
#include "image_compare.h"
#include "opencl_test_device.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace rc {
namespace {

using test::environmentOf;

TEST(KernelPath, TheSwitchReadsZeroOffOneOnAndRefusesTheRest)
{
    EXPECT_TRUE(avx512AllowedBy(environmentOf({})));
    for (const char* on : {"1", "on"})
        EXPECT_TRUE(avx512AllowedBy(environmentOf({{kAvx512Switch, on}}))) << on;
    for (const char* off : {"0", "off"})
        EXPECT_FALSE(avx512AllowedBy(environmentOf({{kAvx512Switch, off}}))) << off;
    for (const char* bad : {"", "yes", "OFF ", "2", "\x1b[31m"}) {
        try {
            avx512AllowedBy(environmentOf({{kAvx512Switch, bad}}));
            ADD_FAILURE() << "accepted \"" << bad << "\"";
        } catch (const UsageError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(kAvx512Switch), std::string::npos) << message;
            EXPECT_NE(message.find("allowed: 0 or off"), std::string::npos) << message;
            EXPECT_EQ(message.find('\x1b'), std::string::npos) << "echoed raw: " << message;
        }
    }
}

TEST(KernelPath, TheSwitchOffBecomesTheBuildOptionThatKeepsThePortableCode)
{
    ProgramConfig config;
    EXPECT_EQ(buildOptions(config).find("RC_AVX512"), std::string::npos);
    config.avx512_allowed = false;
    EXPECT_NE(buildOptions(config).find(" -DRC_AVX512=0"), std::string::npos)
        << buildOptions(config);
}

bool cpuHasAvx512()
{
    return __builtin_cpu_supports("avx512f");
}

bool isPoclDevice(const cl::Device& device)
{
    return isPoclPlatform(cl::Platform(device.getInfo<CL_DEVICE_PLATFORM>()).getInfo<CL_PLATFORM_NAME>());
}

// PoCL compiles for the host CPU unless told another target (its kernel library
// variant, cmake/pocl_code_generation.cmake).
bool poclTargetsTheHost()
{
    const char* library = std::getenv("POCL_KERNELLIB_NAME");
    return !std::getenv("POCL_LLVM_CPU_NAME") && (!library || std::strcmp(library, "avx512") == 0);
}

bool expectAvx512Path(const cl::Device& device)
{
    return isPoclDevice(device) && cpuHasAvx512() && poclTargetsTheHost() &&
           avx512AllowedBy(processEnvironment());
}

TEST(KernelPath, EachDeviceTakesThePathItsCompilerTargetsAndTheSwitchTurnsItOff)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    const Renderer chosen(device, scene);
    EXPECT_EQ(chosen.kernelPath(), expectAvx512Path(device) ? KernelPath::Avx512
                                                           : KernelPath::Portable)
        << device.getInfo<CL_DEVICE_NAME>() << ", CPU with AVX-512: " << cpuHasAvx512();
    RendererOptions portable;
    portable.avx512 = false;
    EXPECT_EQ(Renderer(device, scene, portable).kernelPath(), KernelPath::Portable);
    RendererOptions scalar; // the AVX-512 path is for 16 lanes only
    scalar.lanes = 1;
    EXPECT_EQ(Renderer(device, scene, scalar).kernelPath(), KernelPath::Portable);
}

TEST(KernelPath, TheTwoPathsDifferInTheLastBitOfAFewPixelsOfThe4kFrame)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    Renderer chosen(device, scene);
    if (chosen.kernelPath() != KernelPath::Avx512)
        GTEST_SKIP() << "the AVX-512 path does not run on " << device.getInfo<CL_DEVICE_NAME>();
    RendererOptions options;
    options.avx512 = false;
    Renderer portable(device, scene, options);
    constexpr int kWidth = 3840, kHeight = 2160;
    Image a, b;
    chosen.render(kWidth, kHeight, a);
    portable.render(kWidth, kHeight, b);
    const auto cmp = test::compareImages(a, b, 0);
    EXPECT_FALSE(cmp.beyond.empty()) << "the switch changed nothing";
    EXPECT_LE(cmp.max_delta, 1) << "more than the last bit: " << test::describe(cmp.beyond.front());
    constexpr double kFewPixels = 1e-3; // far more than the paths differ by (docs/accuracy.md)
    EXPECT_LT(double(cmp.beyond.size()) / (double(kWidth) * kHeight), kFewPixels);
}

} // namespace
} // namespace rc
