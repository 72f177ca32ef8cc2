// What the cache folder trusts (host/opencl/cache_folder.h, cache_entry.h): entries are
// read only when they are small regular files, never through a link, never blocking on a
// FIFO; folders are used only when they are real folders of this user that no one else can
// write; a relative XDG_CACHE_HOME is ignored; abandoned temporary entries are swept.
#include "environment_of.h"
#include "host/opencl/cache_entry.h"
#include "host/opencl/cache_folder.h"
#include "host/opencl/program_cache.h"
#include "host/render/launch_cache.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rc {
namespace {

constexpr std::size_t kLimit = 1024;

void writeFile(const fs::path& path, const std::string& bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

TEST(CacheEntry, ARegularFileWithinTheLimitIsRead)
{
    const fs::path folder = test::freshTestFolder("cache-entry");
    writeFile(folder / "entry", "bytes");
    const CacheEntryRead read = readCacheEntry(folder / "entry", kLimit);
    EXPECT_EQ(read.bytes, "bytes");
    EXPECT_EQ(read.problem, "");
    const CacheEntryRead missing = readCacheEntry(folder / "none", kLimit);
    EXPECT_EQ(missing.bytes, std::nullopt);
    EXPECT_EQ(missing.problem, "") << "a plain miss says nothing";
    fs::remove_all(folder);
}

TEST(CacheEntry, AFifoIsAMissAndDoesNotBlock)
{
    const fs::path folder = test::freshTestFolder("cache-entry");
    ASSERT_EQ(::mkfifo((folder / "entry").c_str(), 0600), 0);
    const auto start = std::chrono::steady_clock::now();
    const CacheEntryRead read = readCacheEntry(folder / "entry", kLimit);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    EXPECT_EQ(read.bytes, std::nullopt);
    EXPECT_EQ(read.problem, "it is not a regular file");
    fs::remove_all(folder);
}

TEST(CacheEntry, ALinkIsNotFollowedEvenToARegularFile)
{
    const fs::path folder = test::freshTestFolder("cache-entry");
    writeFile(folder / "target", "bytes");
    fs::create_symlink(folder / "target", folder / "entry");
    fs::create_symlink("/dev/zero", folder / "zero");
    for (const char* name : {"entry", "zero"}) {
        const CacheEntryRead read = readCacheEntry(folder / name, kLimit);
        EXPECT_EQ(read.bytes, std::nullopt) << name;
        EXPECT_EQ(read.problem, "it is a symbolic link") << name;
    }
    fs::remove_all(folder);
}

TEST(CacheEntry, AFileOverTheLimitIsNotRead)
{
    const fs::path folder = test::freshTestFolder("cache-entry");
    writeFile(folder / "entry", std::string(kLimit + 1, 'x'));
    const CacheEntryRead read = readCacheEntry(folder / "entry", kLimit);
    EXPECT_EQ(read.bytes, std::nullopt);
    EXPECT_EQ(read.problem, "it is 1025 bytes; allowed: at most 1024");
    writeFile(folder / "entry", std::string(kLimit, 'x'));
    EXPECT_EQ(readCacheEntry(folder / "entry", kLimit).bytes->size(), kLimit);
    fs::remove_all(folder);
}

TEST(CacheEntry, ADeviceIsNotRead)
{
    const CacheEntryRead read = readCacheEntry("/dev/zero", kLimit);
    EXPECT_EQ(read.bytes, std::nullopt);
    EXPECT_EQ(read.problem, "it is not a regular file");
}

TEST(CacheFolderTrust, OnlyARealPrivateFolderOfThisUserIsTrusted)
{
    const fs::path folder = test::freshTestFolder("cache-trust");
    EXPECT_EQ(untrustedFolderProblem(folder / "missing"), std::nullopt);
    fs::create_directory(folder / "own");
    ::chmod((folder / "own").c_str(), 0755);
    EXPECT_EQ(untrustedFolderProblem(folder / "own"), std::nullopt);

    fs::create_directory(folder / "shared");
    ::chmod((folder / "shared").c_str(), 0777);
    const auto shared = untrustedFolderProblem(folder / "shared");
    ASSERT_TRUE(shared);
    EXPECT_NE(shared->find("is writable by others (mode 0777)"), std::string::npos) << *shared;
    ::chmod((folder / "shared").c_str(), 0775);
    EXPECT_TRUE(untrustedFolderProblem(folder / "shared")) << "group-writable";

    fs::create_directory_symlink(folder / "own", folder / "link");
    const auto link = untrustedFolderProblem(folder / "link");
    ASSERT_TRUE(link);
    EXPECT_NE(link->find("is a symbolic link"), std::string::npos) << *link;

    writeFile(folder / "file", "x");
    EXPECT_TRUE(untrustedFolderProblem(folder / "file"));
    fs::remove_all(folder);
}

TEST(CacheFolderTrust, AFolderOfAnotherUserIsNotTrusted)
{
    if (::geteuid() != 0)
        GTEST_SKIP() << "needs root to give a folder to another user";
    const fs::path folder = test::freshTestFolder("cache-trust");
    constexpr uid_t kNobody = 65534;
    fs::create_directory(folder / "theirs");
    ASSERT_EQ(::chown((folder / "theirs").c_str(), kNobody, kNobody), 0);
    const auto problem = untrustedFolderProblem(folder / "theirs");
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("is owned by user 65534, not by this one (0)"), std::string::npos)
        << *problem;
    fs::remove_all(folder);
}

TEST(CacheFolderTrust, ARelativeXdgCacheHomeOrHomeIsIgnored)
{
    using test::environmentOf;
    EXPECT_EQ(cacheFolder(environmentOf({{"XDG_CACHE_HOME", "rel"}, {"HOME", "/h"}})),
              "/h/.cache/raycaster");
    EXPECT_EQ(cacheFolder(environmentOf({{"XDG_CACHE_HOME", "rel"}, {"HOME", "h"}})), "");
}

TEST(LaunchCacheEntries, AFifoOrALinkIsAMissWithANote)
{
    const fs::path folder = test::freshTestFolder("launch-entries");
    const LaunchCache cache(folder);
    ASSERT_TRUE(cache.store("key", LaunchShape{16, std::nullopt}));
    std::string note;
    ASSERT_TRUE(cache.shape("key", &note));
    EXPECT_EQ(note, "");
    fs::path entry;
    for (const auto& file : fs::directory_iterator(folder / kLaunchSubfolder))
        entry = file.path();
    fs::remove(entry);
    ASSERT_EQ(::mkfifo(entry.c_str(), 0600), 0);
    EXPECT_EQ(cache.shape("key", &note), std::nullopt);
    EXPECT_NE(note.find("is not used (it is not a regular file)"), std::string::npos) << note;
    fs::remove(entry);
    fs::create_symlink("/dev/zero", entry);
    EXPECT_EQ(cache.shape("key", &note), std::nullopt);
    EXPECT_NE(note.find("is not used (it is a symbolic link)"), std::string::npos) << note;
    fs::remove_all(folder);
}

TEST(ProgramCacheEntries, AFifoIsAMissWithANote)
{
    const fs::path folder = test::freshTestFolder("program-entries");
    const ProgramCache cache(folder);
    const ProgramBinary binary{1, 2, 3};
    ASSERT_TRUE(cache.store("key", binary));
    std::string note;
    EXPECT_EQ(cache.load("key", &note), binary);
    EXPECT_EQ(note, "");
    fs::remove(cache.entryPath("key"));
    ASSERT_EQ(::mkfifo(cache.entryPath("key").c_str(), 0600), 0);
    EXPECT_EQ(cache.load("key", &note), std::nullopt);
    EXPECT_NE(note.find("is not used (it is not a regular file)"), std::string::npos) << note;
    fs::remove_all(folder);
}

TEST(LaunchCacheEntries, AbandonedTemporaryEntriesAreSweptOnTheNextStore)
{
    const fs::path folder = test::freshTestFolder("launch-entries");
    const LaunchCache cache(folder);
    ASSERT_TRUE(cache.store("key", LaunchShape{16, std::nullopt}));
    const fs::path old = folder / kLaunchSubfolder / (std::string("x.txt") + kPartialEntryMark + "a");
    const fs::path fresh = folder / kLaunchSubfolder / (std::string("y.txt") + kPartialEntryMark + "b");
    writeFile(old, "partial");
    writeFile(fresh, "partial");
    fs::last_write_time(old, fs::file_time_type::clock::now() - std::chrono::hours(2));
    ASSERT_TRUE(cache.store("other", LaunchShape{8, std::nullopt}));
    EXPECT_FALSE(fs::exists(old));
    EXPECT_TRUE(fs::exists(fresh)) << "a writer may still be at work on it";
    fs::remove_all(folder);
}

TEST(CacheFolderTrust, EntriesGoIntoPrivateSubfolders)
{
    const fs::path folder = test::freshTestFolder("cache-trust");
    ASSERT_TRUE(LaunchCache(folder).store("key", LaunchShape{16, std::nullopt}));
    struct stat status {};
    ASSERT_EQ(::stat((folder / kLaunchSubfolder).c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 0777, 0700u);
    fs::remove_all(folder);
}

} // namespace
} // namespace rc
