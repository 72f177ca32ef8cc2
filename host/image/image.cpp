#include "host/image/image.h"

#include "host/errors.h"
#include "host/image/temporary_file.h"
#include "host/message_text.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_BMP
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace rc {

namespace {

constexpr int kRgbChannels = 3;

std::string lowercase(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

// Top row first, alpha dropped: the layout stb's writers take.
std::vector<std::uint8_t> topDownRgb(const Image& image)
{
    std::vector<std::uint8_t> rgb(std::size_t(image.width) * image.height * kRgbChannels);
    std::size_t out = 0;
    for (int j = image.height - 1; j >= 0; --j)
        for (int i = 0; i < image.width; ++i) {
            const std::uint8_t* p = image.pixel(i, j);
            rgb[out++] = p[0];
            rgb[out++] = p[1];
            rgb[out++] = p[2];
        }
    return rgb;
}

void appendToFile(void* context, void* data, int size)
{
    static_cast<TemporaryFile*>(context)->append(data, size);
}

bool writeImageFile(const std::filesystem::path& path, const Image& image, bool overwrite)
{
    const ImageFormat format = imageFormatFor(path);
    const std::vector<std::uint8_t> rgb = topDownRgb(image);
    TemporaryFile file(path);
    const int stride = image.width * kRgbChannels;
    const int ok = format == ImageFormat::Bmp
                       ? stbi_write_bmp_to_func(appendToFile, &file, image.width, image.height,
                                                kRgbChannels, rgb.data())
                       : stbi_write_png_to_func(appendToFile, &file, image.width, image.height,
                                                kRgbChannels, rgb.data(), stride);
    if (!ok)
        throw RuntimeFailure("cannot encode " + shownPath(path.string()));
    return file.commit(overwrite);
}

} // namespace

ImageFormat imageFormatFor(const std::filesystem::path& path)
{
    const std::string name = "output file " + quotedEscaped(path.string());
    const std::string ext = lowercase(path.extension().string());
    if (ext == ".bmp")
        return ImageFormat::Bmp;
    if (ext == ".png")
        return ImageFormat::Png;
    const std::string filename = lowercase(path.filename().string());
    if (filename.empty())
        throw UsageError(name + " has no file name; allowed: NAME.bmp or NAME.png");
    if (filename == ".bmp" || filename == ".png") // a dot file: all name, no extension
        throw UsageError(name + " has no name before its extension; allowed: NAME.bmp or " +
                         "NAME.png");
    throw UsageError(name + " has extension " + quotedEscaped(ext) + "; allowed: .bmp or .png");
}

void writeImage(const std::filesystem::path& path, const Image& image)
{
    writeImageFile(path, image, true);
}

bool writeImageIfAbsent(const std::filesystem::path& path, const Image& image)
{
    return writeImageFile(path, image, false);
}

namespace {

constexpr int kMaxNumber = 9999;

std::filesystem::path numberedName(const std::filesystem::path& folder, const std::string& prefix,
                                   int n)
{
    char name[32];
    std::snprintf(name, sizeof name, "-%04d.bmp", n);
    return folder / (prefix + name);
}

RuntimeFailure noFreeNumberedName(const std::filesystem::path& folder, const std::string& prefix)
{
    return RuntimeFailure("no free file name " + prefix + "-0001.bmp .. " + prefix +
                          "-9999.bmp in " + shownPath(folder.string()));
}

} // namespace

void checkFreeNumberedName(const std::filesystem::path& folder, const std::string& prefix)
{
    for (int n = 1; n <= kMaxNumber; ++n) {
        std::error_code error;
        if (!std::filesystem::exists(std::filesystem::symlink_status(numberedName(folder, prefix, n), error)))
            return;
    }
    throw noFreeNumberedName(folder, prefix);
}

std::filesystem::path writeNumberedImage(const std::filesystem::path& folder,
                                         const std::string& prefix, const Image& image)
{
    for (int n = 1; n <= kMaxNumber; ++n) {
        const std::filesystem::path path = numberedName(folder, prefix, n);
        if (std::filesystem::exists(path))
            continue; // cheap skip; writeImageIfAbsent is what guarantees no overwrite
        if (writeImageIfAbsent(path, image))
            return path;
    }
    throw noFreeNumberedName(folder, prefix);
}

Image readImage(const std::filesystem::path& path)
{
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, kBytesPerPixel);
    if (!data)
        throw RuntimeFailure("cannot read image " + shownPath(path.string()) + ": " + stbi_failure_reason());
    Image image(w, h);
    const std::size_t row_bytes = std::size_t(w) * kBytesPerPixel;
    for (int j = 0; j < h; ++j) // stb gives the top row first
        std::memcpy(image.pixel(0, j), data + std::size_t(h - 1 - j) * row_bytes, row_bytes);
    stbi_image_free(data);
    return image;
}

} // namespace rc
