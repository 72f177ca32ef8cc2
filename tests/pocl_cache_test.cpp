// PoCL's kernel cache folder as PoCL works it out, and the write check behind the hint
// that names it when PoCL hides its devices or fails a build because of it.
#include "environment_of.h"
#include "host/opencl/pocl_cache.h"
#include "host/opencl/pocl_threads.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

namespace fs = std::filesystem;

namespace rc {
namespace {

using test::environmentOf;

// A variable of this process's environment as it was, put back at the end of a test.
class SavedVariable {
public:
    explicit SavedVariable(const char* name) : name_(name)
    {
        if (const char* v = std::getenv(name))
            saved_ = v;
    }
    ~SavedVariable()
    {
        if (saved_)
            ::setenv(name_, saved_->c_str(), 1);
        else
            ::unsetenv(name_);
    }
    SavedVariable(const SavedVariable&) = delete;
    SavedVariable& operator=(const SavedVariable&) = delete;

private:
    const char* name_;
    std::optional<std::string> saved_;
};

constexpr const char* kAffinity = "POCL_AFFINITY";

TEST(PoclCache, FolderFollowsPoclsOrderOfVariables)
{
    EXPECT_EQ(poclCacheFolder(environmentOf(
                  {{"POCL_CACHE_DIR", "/x/y"}, {"XDG_CACHE_HOME", "/c"}, {"HOME", "/h"}})),
              "/x/y");
    EXPECT_EQ(poclCacheFolder(environmentOf({{"XDG_CACHE_HOME", "/c"}, {"HOME", "/h"}})),
              "/c/pocl/kcache");
    EXPECT_EQ(poclCacheFolder(environmentOf({{"XDG_CACHE_HOME", ""}, {"HOME", "/h"}})),
              "/h/.cache/pocl/kcache");
    EXPECT_EQ(poclCacheFolder(environmentOf({})), "/tmp/pocl/kcache");
    EXPECT_EQ(poclCacheFolder(environmentOf({{"HOME", ""}})), "/.cache/pocl/kcache");
    EXPECT_EQ(poclCacheFolder(environmentOf({{"POCL_KERNEL_CACHE", "0"}, {"HOME", "/h"}})),
              "/h/.cache/pocl/uncached");
    EXPECT_EQ(poclCacheFolder(environmentOf({{"POCL_KERNEL_CACHE", "1"}, {"HOME", "/h"}})),
              "/h/.cache/pocl/kcache");
}

TEST(PoclCache, WritableFolderHasNoProblemAndIsLeftEmpty)
{
    const fs::path folder = test::freshTestFolder("pocl-cache");
    EXPECT_EQ(folderWriteProblem(folder), std::nullopt);
    EXPECT_EQ(folderWriteProblem(folder / "made" / "on demand"), std::nullopt);
    EXPECT_TRUE(fs::is_directory(folder / "made" / "on demand"));
    EXPECT_TRUE(fs::is_empty(folder / "made" / "on demand"));
    fs::remove_all(folder);
}

// Cases that fail for root too: a file where the folder should be, a folder below a
// file, a folder in /proc.
TEST(PoclCache, UnwritableFoldersSayWhy)
{
    const fs::path folder = test::freshTestFolder("pocl-cache");
    {
        std::ofstream(folder / "file") << "x";
    }
    EXPECT_EQ(folderWriteProblem(folder / "file"), "it is not a folder");
    const auto below_a_file = folderWriteProblem(folder / "file" / "cache");
    ASSERT_TRUE(below_a_file);
    EXPECT_EQ(below_a_file->rfind("creating it: ", 0), 0u) << *below_a_file;
    EXPECT_TRUE(folderWriteProblem("/proc/raycaster-no-such-folder"));
    fs::remove_all(folder);
}

TEST(PoclCache, ProblemNamesTheFolderAndTheFix)
{
    const fs::path folder = test::freshTestFolder("pocl-cache");
    {
        std::ofstream(folder / "file") << "x";
    }
    const SavedVariable saved("POCL_CACHE_DIR");
    ::setenv("POCL_CACHE_DIR", (folder / "file").c_str(), 1);
    EXPECT_EQ(poclCacheProblem(), "PoCL's kernel cache folder \"" + (folder / "file").string() +
                                      "\" is not writable (it is not a folder); set "
                                      "POCL_CACHE_DIR to a writable folder");
    ::setenv("POCL_CACHE_DIR", folder.c_str(), 1);
    EXPECT_EQ(poclCacheProblem(), std::nullopt);
    fs::remove_all(folder);
}

TEST(PoclCache, PlatformIsKnownByItsName)
{
    EXPECT_TRUE(isPoclPlatform("Portable Computing Language"));
    EXPECT_FALSE(isPoclPlatform("rusticl"));
    EXPECT_FALSE(isPoclPlatform("NVIDIA CUDA"));
}

TEST(PoclThreads, PinnedWhereTheUserChoseNothing)
{
    const SavedVariable saved(kAffinity);
    ::unsetenv(kAffinity);
    pinPoclThreadsUnlessChosen();
    ASSERT_NE(std::getenv(kAffinity), nullptr);
    EXPECT_STREQ(std::getenv(kAffinity), "1");
}

TEST(PoclThreads, TheUsersChoiceIsKept)
{
    const SavedVariable saved(kAffinity);
    ::setenv(kAffinity, "0", 1);
    pinPoclThreadsUnlessChosen();
    EXPECT_STREQ(std::getenv(kAffinity), "0");
}

} // namespace
} // namespace rc
