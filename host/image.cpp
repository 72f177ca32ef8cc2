#include "host/image.h"

#include "host/errors.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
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
constexpr mode_t kFileMode = 0644; // rw-r--r--, like any file the user writes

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

// A file descriptor that is closed (and its file removed) unless committed.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::filesystem::path& target)
        : path_(target.parent_path() / ("." + target.filename().string() + ".XXXXXX"))
    {
        std::string name = path_.string();
        fd_ = ::mkstemp(name.data());
        if (fd_ < 0)
            throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(errno));
        path_ = name;
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile()
    {
        if (fd_ >= 0)
            ::close(fd_);
        if (!committed_)
            ::unlink(path_.c_str());
    }

    void append(const void* data, int size)
    {
        const auto* bytes = static_cast<const char*>(data);
        while (size > 0 && !failed_) {
            const ssize_t n = ::write(fd_, bytes, std::size_t(size));
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0) {
                failed_ = true;
                error_ = errno;
                break;
            }
            bytes += n;
            size -= int(n);
        }
    }

    // Flushes and moves the file to `target`. With `overwrite` false an existing target
    // is left alone and false returned (link() refuses to replace, so no check can race).
    bool commit(const std::filesystem::path& target, bool overwrite)
    {
        if (failed_)
            throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(error_));
        const bool flushed = ::fsync(fd_) == 0;
        const bool closed = ::close(fd_) == 0;
        fd_ = -1;
        if (!flushed || !closed)
            throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(errno));
        ::chmod(path_.c_str(), kFileMode);
        if (overwrite) {
            if (::rename(path_.c_str(), target.c_str()) != 0)
                throw RuntimeFailure("cannot write " + target.string() + ": " +
                                     std::strerror(errno));
            committed_ = true; // renamed: nothing left to remove
            return true;
        }
        // linked: the destructor removes the temporary name, the target keeps the data
        if (::link(path_.c_str(), target.c_str()) == 0)
            return true;
        if (errno == EEXIST)
            return false;
        throw RuntimeFailure("cannot write " + target.string() + ": " + std::strerror(errno));
    }

private:
    std::filesystem::path path_;
    int fd_ = -1;
    bool committed_ = false;
    bool failed_ = false;
    int error_ = 0;
};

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
        throw RuntimeFailure("cannot encode " + path.string());
    return file.commit(path, overwrite);
}

} // namespace

ImageFormat imageFormatFor(const std::filesystem::path& path)
{
    const std::string ext = lowercase(path.extension().string());
    if (ext == ".bmp")
        return ImageFormat::Bmp;
    if (ext == ".png")
        return ImageFormat::Png;
    throw UsageError("output file " + path.string() + " has extension '" + ext +
                     "'; allowed: .bmp or .png");
}

void writeImage(const std::filesystem::path& path, const Image& image)
{
    writeImageFile(path, image, true);
}

bool writeImageIfAbsent(const std::filesystem::path& path, const Image& image)
{
    return writeImageFile(path, image, false);
}

std::filesystem::path writeNumberedImage(const std::filesystem::path& folder,
                                         const std::string& prefix, const Image& image)
{
    constexpr int kMaxNumber = 9999;
    for (int n = 1; n <= kMaxNumber; ++n) {
        char name[32];
        std::snprintf(name, sizeof name, "-%04d.bmp", n);
        const std::filesystem::path path = folder / (prefix + name);
        if (std::filesystem::exists(path))
            continue; // cheap skip; writeImageIfAbsent is what guarantees no overwrite
        if (writeImageIfAbsent(path, image))
            return path;
    }
    throw RuntimeFailure("no free file name " + prefix + "-0001.bmp .. " + prefix +
                         "-9999.bmp in " + folder.string());
}

Image readImage(const std::filesystem::path& path)
{
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, kBytesPerPixel);
    if (!data)
        throw RuntimeFailure("cannot read image " + path.string() + ": " + stbi_failure_reason());
    Image image(w, h);
    const std::size_t row_bytes = std::size_t(w) * kBytesPerPixel;
    for (int j = 0; j < h; ++j) // stb gives the top row first
        std::memcpy(image.pixel(0, j), data + std::size_t(h - 1 - j) * row_bytes, row_bytes);
    stbi_image_free(data);
    return image;
}

} // namespace rc
