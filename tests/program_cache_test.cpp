// The on-disk cache of built programs: what it stores and refuses, how it stays bounded,
// and that a program loaded from it renders exactly what a fresh build renders.
#include "environment_of.h"
#include "host/opencl/cache_folder.h"
#include "host/opencl/pocl_cache.h"
#include "host/opencl/program.h"
#include "host/opencl/program_cache.h"
#include "host/render/renderer.h"
#include "image_compare.h"
#include "opencl_test_device.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

namespace fs = std::filesystem;

namespace rc {
namespace {

using test::environmentOf;

const ProgramBinary kBinary{0x7f, 'E', 'L', 'F', 0, 1, 2, 3};

std::size_t entriesIn(const fs::path& folder)
{
    std::size_t count = 0;
    if (!fs::exists(folder / "programs"))
        return 0;
    for (const auto& file : fs::directory_iterator(folder / "programs"))
        count += file.path().extension() == ".clbin";
    return count;
}

TEST(CacheFolder, FollowsXdgThenHome)
{
    EXPECT_EQ(cacheFolder(environmentOf({{"XDG_CACHE_HOME", "/c"}, {"HOME", "/h"}})),
              "/c/raycaster");
    EXPECT_EQ(cacheFolder(environmentOf({{"XDG_CACHE_HOME", ""}, {"HOME", "/h"}})),
              "/h/.cache/raycaster");
    EXPECT_EQ(cacheFolder(environmentOf({})), "");
}

TEST(ProgramCache, StoresAndLoadsUnderExactlyItsKey)
{
    const fs::path folder = test::freshTestFolder("program-cache");
    const ProgramCache cache(folder);
    EXPECT_EQ(cache.load("key"), std::nullopt);
    ASSERT_TRUE(cache.store("key", kBinary));
    EXPECT_EQ(cache.load("key"), kBinary);
    EXPECT_EQ(cache.load("key "), std::nullopt);
    EXPECT_EQ(entriesIn(folder), 1u);
    fs::remove_all(folder);
}

// A file at the entry's name that holds another key (a hash collision) or no header is a
// miss, not a program.
TEST(ProgramCache, ForeignOrDamagedEntriesAreMisses)
{
    const fs::path folder = test::freshTestFolder("program-cache");
    const ProgramCache cache(folder);
    ASSERT_TRUE(cache.store("other key", kBinary));
    fs::rename(cache.entryPath("other key"), cache.entryPath("key"));
    EXPECT_EQ(cache.load("key"), std::nullopt);
    std::ofstream(cache.entryPath("key"), std::ios::trunc) << "raycaster-program-1\nkey\n";
    EXPECT_EQ(cache.load("key"), std::nullopt) << "a header with no binary";
    ASSERT_TRUE(cache.store("key", kBinary));
    fs::resize_file(cache.entryPath("key"), fs::file_size(cache.entryPath("key")) - 1);
    EXPECT_EQ(cache.load("key"), std::nullopt) << "a truncated binary";
    std::ofstream(cache.entryPath("key"), std::ios::trunc) << "garbage";
    EXPECT_EQ(cache.load("key"), std::nullopt);
    fs::remove_all(folder);
}

TEST(ProgramCache, HoldsAtMostItsLimitDroppingTheLeastRecentlyUsed)
{
    const fs::path folder = test::freshTestFolder("program-cache");
    const ProgramCache cache(folder);
    const auto old = fs::file_time_type::clock::now() - std::chrono::hours(2);
    ASSERT_TRUE(cache.store("first", kBinary));
    ASSERT_TRUE(cache.store("second", kBinary));
    fs::last_write_time(cache.entryPath("first"), old);
    fs::last_write_time(cache.entryPath("second"), old - std::chrono::minutes(1));
    ASSERT_TRUE(cache.load("first")); // a use: "second" is now the oldest
    for (std::size_t i = 0; i < kMaxCachedPrograms - 1; ++i)
        ASSERT_TRUE(cache.store("entry " + std::to_string(i), kBinary));
    EXPECT_EQ(entriesIn(folder), kMaxCachedPrograms);
    EXPECT_TRUE(cache.load("first"));
    EXPECT_EQ(cache.load("second"), std::nullopt);
    fs::remove_all(folder);
}

// The bytes bound: where the entries together would pass it, the least recently used go
// until they fit, however few are left, but the one just stored stays.
TEST(ProgramCache, HoldsAtMostItsBytesDroppingTheLeastRecentlyUsed)
{
    const fs::path folder = test::freshTestFolder("program-cache");
    const ProgramBinary large(1000, 0x5a);
    const ProgramCache measure(folder / "measure");
    ASSERT_TRUE(measure.store("a", large));
    const std::uintmax_t entry_bytes = fs::file_size(measure.entryPath("a"));
    const ProgramCache cache(folder, ProgramCacheLimits{100, 3 * entry_bytes});
    const auto now = fs::file_time_type::clock::now();
    for (const char* key : {"a", "b", "c"}) {
        ASSERT_TRUE(cache.store(key, large));
        ASSERT_EQ(fs::file_size(cache.entryPath(key)), entry_bytes);
    }
    fs::last_write_time(cache.entryPath("a"), now - std::chrono::minutes(3));
    fs::last_write_time(cache.entryPath("b"), now - std::chrono::minutes(2));
    fs::last_write_time(cache.entryPath("c"), now - std::chrono::minutes(1));
    ASSERT_TRUE(cache.load("a")); // a use: "b" is now the oldest
    ASSERT_TRUE(cache.store("d", large));
    EXPECT_EQ(entriesIn(folder), 3u);
    EXPECT_EQ(cache.load("b"), std::nullopt);
    EXPECT_TRUE(cache.load("a") && cache.load("c") && cache.load("d"));

    const ProgramCache tiny(folder, ProgramCacheLimits{100, entry_bytes / 2});
    ASSERT_TRUE(tiny.store("e", large));
    EXPECT_EQ(entriesIn(folder), 1u) << "only the newest entry, larger than the bound, stays";
    EXPECT_TRUE(tiny.load("e"));
    fs::remove_all(folder);
}

TEST(ProgramCache, RemovesPartialFilesOfKilledRunsOnly)
{
    const fs::path folder = test::freshTestFolder("program-cache");
    const ProgramCache cache(folder);
    ASSERT_TRUE(cache.store("key", kBinary));
    const fs::path abandoned = cache.entryPath("a").string() + ".partial-1";
    const fs::path in_progress = cache.entryPath("b").string() + ".partial-2";
    std::ofstream(abandoned) << "x";
    std::ofstream(in_progress) << "x";
    fs::last_write_time(abandoned, fs::file_time_type::clock::now() - std::chrono::hours(2));
    ASSERT_TRUE(cache.store("key 2", kBinary));
    EXPECT_FALSE(fs::exists(abandoned));
    EXPECT_TRUE(fs::exists(in_progress));
    fs::remove_all(folder);
}

TEST(ProgramCache, UnwritableOrDisabledKeepsNothing)
{
    const fs::path folder = test::freshTestFolder("program-cache");
    std::ofstream(folder / "file") << "x";
    const ProgramCache below_a_file(folder / "file");
    EXPECT_FALSE(below_a_file.store("key", kBinary));
    EXPECT_EQ(below_a_file.load("key"), std::nullopt);
    const ProgramCache disabled;
    EXPECT_FALSE(disabled.enabled());
    EXPECT_FALSE(disabled.store("key", kBinary));
    fs::remove_all(folder);
}

struct CachedRender {
    Image image;
    bool from_cache = false;
};

CachedRender renderAs4(const cl::Device& device, const fs::path& cache_folder)
{
    RendererOptions options;
    options.cache_folder = cache_folder; // empty: no cache at all
    Renderer renderer(device, as4Scene(), options);
    CachedRender r;
    renderer.render(97, 61, r.image);
    r.from_cache = renderer.programFromCache();
    return r;
}

// The second renderer loads the first one's binary; a damaged entry (its hash line no
// longer matching) is rebuilt from source and replaced. Every image equals an uncached
// build's, bit for bit. Not PoCL's programs, which PoCL's own cache keeps (the next
// test): the intel.* and rusticl.* runs of this test check the cache.
TEST(ProgramCache, CachedProgramsRenderExactlyLikeFreshBuilds)
{
    RC_REQUIRE_DEVICE(device);
    if (!programCacheKeeps(device))
        GTEST_SKIP() << "this device keeps its own programs";
    const fs::path folder = test::freshTestFolder("program-cache");
    const CachedRender fresh = renderAs4(device, {});
    const CachedRender storing = renderAs4(device, folder);
    EXPECT_FALSE(fresh.from_cache);
    EXPECT_FALSE(storing.from_cache);
    ASSERT_EQ(entriesIn(folder), 1u);
    const fs::path entry = fs::directory_iterator(folder / "programs")->path();
    const CachedRender loaded = renderAs4(device, folder);
    EXPECT_TRUE(loaded.from_cache);
    const std::string key_line = [&] {
        std::ifstream in(entry);
        std::string magic, key, hash;
        std::getline(in, magic);
        std::getline(in, key);
        std::getline(in, hash);
        return magic + "\n" + key + "\n" + hash + "\n";
    }();
    std::ofstream(entry, std::ios::trunc) << key_line << "not a program";
    const CachedRender rebuilt = renderAs4(device, folder);
    EXPECT_FALSE(rebuilt.from_cache);
    EXPECT_TRUE(renderAs4(device, folder).from_cache) << "the damaged entry was replaced";
    for (const CachedRender* r : {&storing, &loaded, &rebuilt})
        EXPECT_TRUE(test::compareImages(fresh.image, r->image, 0).beyond.empty());
    fs::remove_all(folder);
}

// PoCL keeps what it builds unless POCL_KERNEL_CACHE turns that off; then its programs
// come to the program cache like any other device's.
TEST(ProgramCache, PoclProgramsAreLeftToPoclsOwnCache)
{
    EXPECT_TRUE(poclKeepsKernels(environmentOf({})));
    EXPECT_TRUE(poclKeepsKernels(environmentOf({{"POCL_KERNEL_CACHE", "1"}})));
    EXPECT_FALSE(poclKeepsKernels(environmentOf({{"POCL_KERNEL_CACHE", "0"}})));
    EXPECT_EQ(poclCacheFolder(environmentOf({{"POCL_KERNEL_CACHE", "0"}, {"HOME", "/h"}})),
              fs::path("/h/.cache/pocl/uncached"));

    RC_REQUIRE_DEVICE(device);
    const cl::Platform platform(device.getInfo<CL_DEVICE_PLATFORM>());
    if (!isPoclPlatform(platform.getInfo<CL_PLATFORM_NAME>())) {
        EXPECT_TRUE(programCacheKeeps(device));
        GTEST_SKIP() << "the program cache keeps this device's programs (the test above)";
    }
    if (std::getenv("POCL_KERNEL_CACHE")) // ctest's pocl_uncached.* run
        GTEST_SKIP() << "POCL_KERNEL_CACHE is set: the test above runs instead";
    EXPECT_FALSE(programCacheKeeps(device));
    ::setenv("POCL_KERNEL_CACHE", "0", 1); // read when asked, as PoCL reads it at start
    EXPECT_TRUE(programCacheKeeps(device));
    ::unsetenv("POCL_KERNEL_CACHE");
    const fs::path folder = test::freshTestFolder("program-cache-pocl");
    const CachedRender fresh = renderAs4(device, {});
    const CachedRender first = renderAs4(device, folder);
    const CachedRender second = renderAs4(device, folder);
    EXPECT_EQ(entriesIn(folder), 0u);
    EXPECT_FALSE(first.from_cache || second.from_cache);
    for (const CachedRender* r : {&first, &second})
        EXPECT_TRUE(test::compareImages(fresh.image, r->image, 0).beyond.empty());
    fs::remove_all(folder);
}

} // namespace
} // namespace rc
