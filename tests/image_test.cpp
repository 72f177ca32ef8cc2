// BMP/PNG writing and reading, and the promise that a failed write leaves nothing.
#include "host/errors.h"
#include "host/image/image.h"
#include "host/image/signal_cleanup.h"
#include "host/image/temporary_file.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace rc {
namespace {

class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override { folder_ = test::freshTestFolder("image-test"); }
    void TearDown() override { fs::remove_all(folder_); }

    // A seeded random image with a distinct bottom row, so a flip would show.
    static Image randomImage(int w, int h, unsigned seed)
    {
        std::mt19937 rng(seed);
        Image image(w, h);
        for (auto& byte : image.rgba)
            byte = std::uint8_t(rng());
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i)
                image.pixel(i, j)[3] = 255; // BMP is 24-bit: alpha reads back opaque
        return image;
    }

    std::vector<fs::path> entries() const
    {
        std::vector<fs::path> out;
        for (const auto& e : fs::directory_iterator(folder_))
            out.push_back(e.path().filename());
        return out;
    }

    fs::path folder_;
};

mode_t permissionsOf(const fs::path& p)
{
    struct stat st {};
    EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
    return st.st_mode & 07777;
}

// Sets the umask for one scope.
class ScopedUmask {
public:
    explicit ScopedUmask(mode_t mask) : old_(::umask(mask)) {}
    ~ScopedUmask() { ::umask(old_); }

private:
    mode_t old_;
};

TEST_F(ImageFiles, BmpRoundTripKeepsEveryPixelAndTheRowOrder)
{
    for (auto [w, h] : {std::pair{1, 1}, {3, 2}, {17, 13}, {64, 48}}) { // odd widths: row padding
        const unsigned seed = unsigned(w * 1000 + h);
        const Image image = randomImage(w, h, seed);
        const fs::path path = folder_ / "round.bmp";
        writeImage(path, image);
        const Image back = readImage(path);
        ASSERT_EQ(back.width, w);
        ASSERT_EQ(back.height, h);
        EXPECT_EQ(back.rgba, image.rgba) << "seed " << seed;
    }
}

TEST_F(ImageFiles, BmpIsTwentyFourBitBottomUp)
{
    Image image(2, 2);
    for (auto& b : image.rgba)
        b = 0;
    image.pixel(0, 0)[0] = 255; // bottom-left red
    image.pixel(0, 0)[3] = 255;
    const fs::path path = folder_ / "layout.bmp";
    writeImage(path, image);
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
    ASSERT_GE(bytes.size(), 54u + 2 * 8);
    EXPECT_EQ(bytes[0], 'B');
    EXPECT_EQ(bytes[1], 'M');
    const int bits = bytes[28] | bytes[29] << 8;
    EXPECT_EQ(bits, 24);
    const int height = int(bytes[22] | bytes[23] << 8 | bytes[24] << 16 | bytes[25] << 24);
    EXPECT_EQ(height, 2) << "positive height: rows stored bottom-up";
    const unsigned offset = bytes[10] | bytes[11] << 8;
    EXPECT_EQ(bytes[offset + 0], 0);   // B of the first stored pixel
    EXPECT_EQ(bytes[offset + 2], 255); // R: the first stored row is the bottom one
}

TEST_F(ImageFiles, PngRoundTrip)
{
    const Image image = randomImage(31, 7, 7);
    const fs::path path = folder_ / "round.png";
    writeImage(path, image);
    EXPECT_EQ(readImage(path).rgba, image.rgba);
}

TEST_F(ImageFiles, UnknownExtensionIsAUsageError)
{
    EXPECT_THROW(writeImage(folder_ / "frame.jpg", randomImage(2, 2, 1)), UsageError);
    EXPECT_THROW(writeImage(folder_ / "frame", randomImage(2, 2, 1)), UsageError);
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageFiles, FolderThatIsAFileFailsAndLeavesNothing)
{
    // Works for root too (CI runs as root, which may write into read-only folders).
    {
        std::ofstream(folder_ / "plain-file") << "x";
    }
    EXPECT_THROW(writeImage(folder_ / "plain-file" / "frame.bmp", randomImage(2, 2, 1)),
                 RuntimeFailure);
    EXPECT_EQ(entries(), std::vector<fs::path>{"plain-file"});
}

TEST_F(ImageFiles, MissingFolderFailsWithThePath)
{
    try {
        writeImage(folder_ / "no-such-folder" / "frame.bmp", randomImage(2, 2, 1));
        FAIL() << "no exception";
    } catch (const RuntimeFailure& e) {
        EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(entries().empty());
}

TEST_F(ImageFiles, WriteOverAFileReplacesItWholeWithNoTemporaryLeft)
{
    const fs::path path = folder_ / "frame.bmp";
    writeImage(path, randomImage(8, 8, 1));
    const Image second = randomImage(4, 4, 2);
    writeImage(path, second);
    EXPECT_EQ(readImage(path).rgba, second.rgba);
    EXPECT_EQ(entries().size(), 1u);
}

TEST_F(ImageFiles, NumberedFramesTakeTheFirstFreeNumberAndNeverOverwrite)
{
    const Image a = randomImage(4, 4, 1), b = randomImage(4, 4, 2), c = randomImage(4, 4, 3);
    EXPECT_EQ(writeNumberedImage(folder_, "raycaster", a).filename(), "raycaster-0001.bmp");
    {
        std::ofstream(folder_ / "raycaster-0002.bmp") << "someone else's file";
    }
    EXPECT_EQ(writeNumberedImage(folder_, "raycaster", b).filename(), "raycaster-0003.bmp");
    EXPECT_FALSE(writeImageIfAbsent(folder_ / "raycaster-0001.bmp", c));
    EXPECT_EQ(readImage(folder_ / "raycaster-0001.bmp").rgba, a.rgba);
    EXPECT_EQ(fs::file_size(folder_ / "raycaster-0002.bmp"),
              std::string("someone else's file").size());
    EXPECT_EQ(entries().size(), 3u) << "no temporary file left behind";
}

// A new file gets 0666 less the umask, not a fixed 0644: under umask 077 it is not world-readable.
TEST_F(ImageFiles, NewFilesGetTheUmask)
{
    const ScopedUmask mask(077);
    writeImage(folder_ / "private.bmp", randomImage(2, 2, 1));
    EXPECT_EQ(permissionsOf(folder_ / "private.bmp"), 0600u);
    EXPECT_EQ(writeNumberedImage(folder_, "raycaster", randomImage(2, 2, 1)).filename(),
              "raycaster-0001.bmp");
    EXPECT_EQ(permissionsOf(folder_ / "raycaster-0001.bmp"), 0600u);
}

// A replaced 0600 file stays 0600, not 0644.
TEST_F(ImageFiles, ReplacedFileKeepsItsMode)
{
    const ScopedUmask mask(022);
    const fs::path path = folder_ / "frame.png";
    writeImage(path, randomImage(2, 2, 1));
    ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
    writeImage(path, randomImage(3, 3, 2));
    EXPECT_EQ(permissionsOf(path), 0600u);
    EXPECT_EQ(readImage(path).width, 3);
}

// A replaced file never keeps setuid, setgid or sticky; a replaced link takes a new file's
// mode (the umask's), not its target's, and its target is left as it was.
TEST_F(ImageFiles, ReplacedFileOrLinkCarriesNoSpecialBits)
{
    const ScopedUmask mask(022);
    const fs::path path = folder_ / "frame.bmp";
    writeImage(path, randomImage(2, 2, 1));
    ASSERT_EQ(::chmod(path.c_str(), 04755), 0);
    writeImage(path, randomImage(2, 2, 2));
    EXPECT_EQ(permissionsOf(path), 0755u);

    const fs::path target = folder_ / "program";
    std::ofstream(target) << "x";
    ASSERT_EQ(::chmod(target.c_str(), 06711), 0);
    const fs::path link = folder_ / "link.bmp";
    fs::create_symlink(target, link);
    writeImage(link, randomImage(2, 2, 3));
    EXPECT_FALSE(fs::is_symlink(link));
    EXPECT_EQ(permissionsOf(link), 0644u);
    EXPECT_EQ(permissionsOf(target), 06711u);
}

// The temporary name does not grow with the target's: 8 bytes longer, it would fail a legal name of
// 249-255 bytes (after the render).
TEST_F(ImageFiles, LongestLegalFileNameWorks)
{
    const std::string name = std::string(255 - 4, 'n') + ".bmp"; // NAME_MAX on Linux
    writeImage(folder_ / name, randomImage(2, 2, 1));
    EXPECT_EQ(entries(), std::vector<fs::path>{name});
}

// Where the folder's file system has O_TMPFILE the image is written unnamed: nothing of it
// is visible, or left by a killed run, until it is complete (host/image/temporary_file.h).
TEST_F(ImageFiles, TheImageIsUnnamedUntilCommittedWhereTheFileSystemAllows)
{
    const int probe = ::open(folder_.c_str(), O_TMPFILE | O_WRONLY, 0600);
    if (probe < 0)
        GTEST_SKIP() << "no O_TMPFILE in " << folder_ << ": " << std::strerror(errno);
    ::close(probe);
    {
        TemporaryFile file(folder_ / "frame.bmp");
        EXPECT_TRUE(file.unnamed());
        file.append("bytes", 5);
        EXPECT_TRUE(entries().empty()) << "visible before the commit";
    } // not committed: nothing at all
    EXPECT_TRUE(entries().empty());
    TemporaryFile file(folder_ / "frame.bmp");
    file.append("bytes", 5);
    ASSERT_TRUE(file.commit(false));
    EXPECT_EQ(entries(), std::vector<fs::path>{"frame.bmp"});
    TemporaryFile second(folder_ / "frame.bmp");
    EXPECT_FALSE(second.commit(false)) << "replaced an existing file";
}

// A fatal signal while a temporary file is registered removes it, and the process still
// dies of that signal.
TEST_F(ImageFiles, FatalSignalRemovesTheRegisteredTemporaryFile)
{
    for (int signal_number : {SIGINT, SIGTERM}) {
        const fs::path temporary = folder_ / ".raycaster-test.tmp";
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            std::signal(signal_number, SIG_DFL);
            installSignalCleanup();
            std::ofstream(temporary) << "half";
            registerTemporaryFile(temporary);
            std::raise(signal_number);
            ::_exit(0); // not reached
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
        EXPECT_TRUE(entries().empty()) << "signal " << signal_number;
    }
}

} // namespace
} // namespace rc
