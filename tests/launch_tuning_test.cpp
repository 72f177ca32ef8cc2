// Lane counts chosen by measurement: the launch cache's keys and contents, the starting
// guess, and that a tuning run's choice is what later renderers launch with.
#include "host/opencl/program.h"
#include "host/render/launch_tuning.h"
#include "host/render/launch_cache.h"
#include "opencl_test_device.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;

namespace rc {
namespace {

TEST(LaunchCache, KeyIgnoresTheLanesButNotTheRestOfTheBuild)
{
    RC_REQUIRE_DEVICE(device);
    const ProgramConfig base = configureProgram(as4Scene(), device, {KernelArithmetic::Float, 4});
    ProgramConfig other_lanes = base;
    other_lanes.lanes = 16;
    ProgramConfig fast = base;
    fast.arithmetic = KernelArithmetic::FastFloat;
    EXPECT_EQ(LaunchCache::keyFor(device, base), LaunchCache::keyFor(device, other_lanes));
    EXPECT_NE(LaunchCache::keyFor(device, base), LaunchCache::keyFor(device, fast));
}

TEST(LaunchCache, StoresLanesUnderExactlyItsKeyAndRejectsOthers)
{
    const fs::path folder = test::freshTestFolder("launch-cache");
    const LaunchCache cache(folder);
    EXPECT_EQ(cache.lanes("key"), std::nullopt);
    ASSERT_TRUE(cache.store("key", 8));
    EXPECT_EQ(cache.lanes("key"), 8u);
    EXPECT_EQ(cache.lanes("other"), std::nullopt);
    ASSERT_TRUE(cache.store("key", 2));
    EXPECT_EQ(cache.lanes("key"), 2u);
    for (const char* bad : {"key\nlanes 3\n", "key\nlanes x\n", "key\nwidth 8\n", "key\n"}) {
        const fs::path entry = fs::directory_iterator(folder / "launch")->path();
        std::ofstream(entry, std::ios::trunc) << bad;
        EXPECT_EQ(cache.lanes("key"), std::nullopt) << bad;
    }
    EXPECT_FALSE(LaunchCache().store("key", 8));
    fs::remove_all(folder);
}

TEST(LaneTuning, CpuDevicesStartAtSixteenLanes)
{
    RC_REQUIRE_DEVICE(device);
    if (!(device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_CPU))
        GTEST_SKIP() << "not a CPU device";
    EXPECT_EQ(startingLaneGuess(device, KernelArithmetic::Float), kCpuLaneGuess);
    RendererOptions options;
    options.cache_folder.clear();
    const Renderer guessed(device, as4Scene(), options);
    EXPECT_EQ(guessed.config().lanes, kCpuLaneGuess);
    EXPECT_EQ(guessed.laneSource(), LaneSource::Guessed);
}

// Every count is timed, the choice is among them, and renderers built afterwards with
// lanes 0 launch with it; an explicit --lanes still wins.
TEST(LaneTuning, ChoiceIsTimedStoredAndUsed)
{
    RC_REQUIRE_DEVICE(device);
    const fs::path folder = test::freshTestFolder("lane-tuning");
    RendererOptions options;
    options.cache_folder = folder;
    const LaneTuning tuning = tuneLanes(device, as4Scene(), 64, 48, options);
    ASSERT_EQ(tuning.timings.size(), 5u);
    for (const LaneTiming& t : tuning.timings)
        EXPECT_GT(t.median_ms, 0) << t.lanes;
    EXPECT_TRUE(isSupportedLaneCount(tuning.fastest));
    EXPECT_TRUE(tuning.stored);

    const Renderer measured(device, as4Scene(), options);
    EXPECT_EQ(measured.laneSource(), LaneSource::Measured);
    EXPECT_EQ(measured.config().lanes, tuning.fastest);

    // The cache, not a coincidence: another stored count is what the next renderer takes.
    const unsigned other = tuning.fastest == 2 ? 4 : 2;
    ASSERT_TRUE(LaunchCache(folder).store(LaunchCache::keyFor(device, measured.config()), other));
    EXPECT_EQ(Renderer(device, as4Scene(), options).config().lanes, other);

    options.lanes = 1;
    const Renderer asked(device, as4Scene(), options);
    EXPECT_EQ(asked.laneSource(), LaneSource::Asked);
    EXPECT_EQ(asked.config().lanes, 1u);
    fs::remove_all(folder);
}

} // namespace
} // namespace rc
