// Launch shapes chosen by measurement: the launch cache's keys and contents, the starting
// guess, that a tuning run's choice is what later renderers launch with, that a paused
// tuning times again, and that every work-group shape gives the same pixels.
#include "host/render/program_config.h"
#include "host/render/launch_cache.h"
#include "host/render/launch_tuning.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "reference_agreement.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(LaunchCache, StoresTheShapeUnderExactlyItsKeyAndRejectsOthers)
{
    const fs::path folder = test::freshTestFolder("launch-cache");
    const LaunchCache cache(folder);
    EXPECT_EQ(cache.shape("key"), std::nullopt);
    const LaunchShape shapes[] = {{8, std::nullopt}, {2, GroupShape{4, 4}}, {16, kDriversGroup}};
    for (const LaunchShape& shape : shapes) {
        ASSERT_TRUE(cache.store("key", shape));
        EXPECT_EQ(cache.shape("key"), shape);
    }
    EXPECT_EQ(cache.shape("other"), std::nullopt);
    const fs::path entry = fs::directory_iterator(folder / "launch")->path();
    // An entry without a group line: the lanes, and the default shape.
    std::ofstream(entry, std::ios::trunc) << "key\nlanes 4\n";
    EXPECT_EQ(cache.shape("key"), (LaunchShape{4, std::nullopt}));
    for (const char* bad :
         {"key\nlanes 3\n", "key\nlanes x\n", "key\nwidth 8\n", "key\n",
          "key\nlanes 4\ngroup 0 1\n", "key\nlanes 4\ngroup 8\n", "key\nlanes 4\ngroup x 1\n",
          "key\nlanes 4\ngroup 8 1 2\n", "key\nlanes 4\ngroups 8 1\n",
          "key\nlanes 4\ngroup 99999 1\n", "key\nlanes 4\ngroup -8 1\n",
          "key\nlanes 4\ngroup driver 1\n", "key\nlanes 4\ngroup 8 1\nlanes 4\n"}) {
        std::ofstream(entry, std::ios::trunc) << bad;
        EXPECT_EQ(cache.shape("key"), std::nullopt) << bad;
    }
    EXPECT_FALSE(LaunchCache().store("key", {8, std::nullopt}));
    fs::remove_all(folder);
}

TEST(LaunchTuning, CpuDevicesStartAtSixteenLanes)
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

// Every count is timed, then the group candidates at the fastest, the choice is among them,
// and renderers built afterwards with lanes 0 launch with it; an explicit --lanes still wins.
TEST(LaunchTuning, ChoiceIsTimedStoredAndUsed)
{
    RC_REQUIRE_DEVICE(device);
    const fs::path folder = test::freshTestFolder("launch-tuning");
    RendererOptions options;
    options.cache_folder = folder;
    const LaunchTuning tuning = tuneLaunch(device, as4Scene(), 64, 48, options);
    ASSERT_TRUE(tuning.completed);
    ASSERT_EQ(tuning.lane_timings.size(), 5u);
    for (const LaunchTiming& t : tuning.lane_timings)
        EXPECT_GT(t.best_ms, 0) << t.shape.lanes;
    // the default shape first, then candidates of groupCandidates() only
    ASSERT_GE(tuning.group_timings.size(), 1u);
    EXPECT_EQ(tuning.group_timings.front().shape.group, std::nullopt);
    const std::vector<GroupShape> candidates = groupCandidates(tuning.chosen.lanes);
    for (std::size_t k = 1; k < tuning.group_timings.size(); ++k)
        EXPECT_NE(
            std::find(candidates.begin(), candidates.end(), *tuning.group_timings[k].shape.group),
            candidates.end());
    const auto timed = [&](const LaunchShape& shape) {
        return std::any_of(tuning.group_timings.begin(), tuning.group_timings.end(),
                           [&](const LaunchTiming& t) { return t.shape == shape; });
    };
    EXPECT_TRUE(timed(tuning.chosen));
    EXPECT_TRUE(isSupportedLaneCount(tuning.chosen.lanes));
    EXPECT_TRUE(tuning.stored);
    EXPECT_EQ(tuning.retimed_frames, 0);

    Renderer measured(device, as4Scene(), options);
    EXPECT_EQ(measured.laneSource(), LaneSource::Measured);
    EXPECT_EQ(measured.config().lanes, tuning.chosen.lanes);
    EXPECT_EQ(measured.groupShape(), tuning.chosen.group);
    Image image;
    measured.render(64, 48, image);
    if (tuning.chosen.group) {
        EXPECT_EQ(measured.launchedGroup(), *tuning.chosen.group);
    }

    // The cache, not a coincidence: another stored shape is what the next renderer takes.
    const LaunchShape other{tuning.chosen.lanes == 2 ? 4u : 2u, GroupShape{4, 2}};
    ASSERT_TRUE(LaunchCache(folder).store(LaunchCache::keyFor(device, measured.config()), other));
    Renderer next(device, as4Scene(), options);
    EXPECT_EQ(next.config().lanes, other.lanes);
    next.render(64, 48, image);
    EXPECT_EQ(next.launchedGroup(), *other.group);

    options.lanes = 1;
    const Renderer asked(device, as4Scene(), options);
    EXPECT_EQ(asked.laneSource(), LaneSource::Asked);
    EXPECT_EQ(asked.config().lanes, 1u);
    EXPECT_EQ(asked.groupShape(), std::nullopt);
    fs::remove_all(folder);
}

// A frame timed across a pause is timed again; one paused every time gives up, keeping nothing.
TEST(LaunchTuning, FramesTimedAcrossAPauseAreTimedAgain)
{
    RC_REQUIRE_DEVICE(device);
    const fs::path folder = test::freshTestFolder("launch-tuning-pauses");
    RendererOptions options;
    options.cache_folder = folder;
    unsigned calls = 0;
    constexpr unsigned kPausedCalls = 6; // three frames timed across a pause
    const TuningPauses few = [&] { return std::min(++calls, kPausedCalls); };
    const LaunchTuning paused = tuneLaunch(device, as4Scene(), 16, 16, options, few);
    EXPECT_TRUE(paused.completed);
    EXPECT_EQ(paused.retimed_frames, int(kPausedCalls / 2));
    EXPECT_TRUE(paused.stored);

    fs::remove_all(folder);
    const TuningPauses always = [&] { return ++calls; };
    const LaunchTuning given_up = tuneLaunch(device, as4Scene(), 16, 16, options, always);
    EXPECT_FALSE(given_up.completed);
    EXPECT_FALSE(given_up.nothing_ran); // it ran, but was paused too often
    EXPECT_FALSE(given_up.stored);
    EXPECT_EQ(given_up.retimed_frames, kMaxRetimedFrames + 1);
    EXPECT_FALSE(fs::exists(folder / "launch"));
    fs::remove_all(folder);
}

// A candidate that cannot run is left out rather than ending the tuning; where none can,
// the tuning says so and keeps nothing. (Tile lists allowed one entry cannot hold AS4's.)
TEST(LaunchTuning, CandidatesThatCannotRunAreLeftOut)
{
    RC_REQUIRE_DEVICE(device);
    const fs::path folder = test::freshTestFolder("launch-tuning-none-run");
    RendererOptions options;
    options.cache_folder = folder;
    options.tiles = TileMode::Always;
    options.max_tile_entries = 1;
    LaunchTuning tuning;
    ASSERT_NO_THROW(tuning = tuneLaunch(device, as4Scene(), 16, 16, options));
    EXPECT_TRUE(tuning.nothing_ran);
    EXPECT_FALSE(tuning.completed);
    EXPECT_FALSE(tuning.stored);
    EXPECT_TRUE(tuning.lane_timings.empty());
    EXPECT_FALSE(fs::exists(folder / "launch"));
    fs::remove_all(folder);
}

// Explicit vector lanes give the default's pixels exactly. Scalar work-items (lanes 1) are
// vectorised across the group by Intel's runtime and rusticl, differently for each shape,
// and their rounding differs with it (up to 1/255 at a few pixels, as between lane counts):
// within the reference tolerance there. PoCL gives the same pixels either way.
void expectSamePixels(const Image& image, const Image& expected, unsigned lanes)
{
    if (lanes > 1) {
        EXPECT_EQ(image.rgba, expected.rgba);
        return;
    }
    const auto cmp = test::compareImages(image, expected, test::kReferenceTolerance);
    EXPECT_LE(cmp.max_delta, test::kReferenceTolerance);
    EXPECT_TRUE(cmp.beyond.empty()) << cmp.beyond.size() << " pixels beyond the tolerance";
}

// The work-group shape is a speed choice only: every candidate gives the default's pixels,
// in both kernels, at sizes no shape divides. One the kernel cannot take gets the default.
TEST(LaunchTuning, EveryGroupShapeGivesTheSamePixels)
{
    RC_REQUIRE_DEVICE(device);
    const Scene scene = as4Scene();
    const GroupShape too_large{unsigned(2 * device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>()), 1};
    // programs built once per lane count (Intel's runtime keeps none itself)
    const fs::path programs = test::freshTestFolder("group-shapes");
    for (const unsigned lanes : {1u, 16u})
        for (const TileMode tiles : {TileMode::Never, TileMode::Always})
            for (const auto& [w, h] : {std::pair{37, 11}, std::pair{333, 77}}) {
                RendererOptions options{KernelArithmetic::Float, lanes, tiles};
                options.cache_folder = programs;
                Image expected;
                Renderer by_default(device, scene, options);
                by_default.render(w, h, expected);
                std::vector<GroupShape> shapes = groupCandidates(lanes);
                shapes.push_back(kDriversGroup); // asked for, though not a CPU candidate
                shapes.push_back(too_large);
                int launched_as_asked = 0;
                for (const GroupShape group : shapes) {
                    SCOPED_TRACE("lanes " + std::to_string(lanes) + " group " + describe(group) +
                                 " " + std::to_string(w) + "x" + std::to_string(h));
                    options.group = group;
                    Renderer renderer(device, scene, options);
                    Image image;
                    renderer.render(w, h, image);
                    expectSamePixels(image, expected, lanes);
                    // as asked, or where the kernel cannot take it (CL_KERNEL_WORK_GROUP_SIZE)
                    // as by default
                    const GroupShape launched = renderer.launchedGroup();
                    EXPECT_TRUE(launched == group || launched == by_default.launchedGroup());
                    launched_as_asked += launched == group;
                    if (group == too_large) {
                        EXPECT_NE(launched, group);
                    }
                }
                EXPECT_GE(launched_as_asked, 1) << "every kernel takes the driver's choice";
            }
    fs::remove_all(programs);
}

} // namespace
} // namespace rc
