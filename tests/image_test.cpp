// BMP/PNG writing and reading, and the promise that a failed write leaves nothing.
#include "host/errors.h"
#include "host/image.h"
#include "test_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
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

} // namespace
} // namespace rc
