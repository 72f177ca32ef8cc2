#include "host/image/image.h"

#include "host/errors.h"
#include "host/image/signal_cleanup.h"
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
constexpr mode_t kNewFileMode = 0666;     // less the umask, like any file the user creates
// What a replaced file keeps: read, write and execute bits, never setuid, setgid or sticky
// (an image is no program, and the run may be root's).
constexpr mode_t kPermissionBits = 0777;
constexpr int kTemporaryRandomChars = 8;
constexpr int kTemporaryNameAttempts = 100;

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

// A short name beside `target` that no other file has yet: ".raycaster-XXXXXXXX.tmp",
// whatever the target's length, so a target name of up to NAME_MAX bytes still works.
std::filesystem::path temporaryNameBeside(const std::filesystem::path& target)
{
    static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    static std::mt19937_64 generator{std::random_device{}()};
    std::string name = ".raycaster-";
    for (int i = 0; i < kTemporaryRandomChars; ++i)
        name += kAlphabet[generator() % (sizeof kAlphabet - 1)];
    return target.parent_path() / (name + ".tmp");
}

// " (in folder /abs/path)" for a relative target, so a message names where it was.
std::string folderNote(const std::filesystem::path& target)
{
    if (target.is_absolute())
        return "";
    std::error_code ec;
    const auto folder = std::filesystem::absolute(target, ec).lexically_normal().parent_path();
    return ec ? "" : " (in folder " + shownPath(folder.string()) + ")";
}

// A file descriptor that is closed (and its file removed) unless committed. While it
// exists, a fatal signal removes the file too (host/image/signal_cleanup.h).
class TemporaryFile {
public:
    explicit TemporaryFile(const std::filesystem::path& target)
    {
        for (int attempt = 0; fd_ < 0 && attempt < kTemporaryNameAttempts; ++attempt) {
            path_ = temporaryNameBeside(target);
            // Registered before it exists: a signal between open() creating the file and a
            // later registration left it behind. A name that turns out to be taken
            // (EEXIST: one in 36^8) is someone else's, and is unregistered at once.
            registerTemporaryFile(path_);
            // the umask applies to kNewFileMode, as for any file the user creates
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, kNewFileMode);
            if (fd_ < 0) {
                const int error = errno;
                unregisterTemporaryFile();
                errno = error;
                if (error != EEXIST)
                    break;
            }
        }
        if (fd_ < 0) {
            const int error = errno;
            throw RuntimeFailure("cannot write " + shownPath(target.string()) + folderNote(target) + ": " +
                                 std::strerror(error));
        }
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile()
    {
        if (fd_ >= 0)
            ::close(fd_);
        if (!committed_)
            ::unlink(path_.c_str());
        unregisterTemporaryFile();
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
    // A replaced file's permission bits are kept.
    bool commit(const std::filesystem::path& target, bool overwrite)
    {
        if (failed_)
            throw RuntimeFailure("cannot write " + shownPath(target.string()) + ": " + std::strerror(error_));
        if (overwrite)
            keepModeOf(target);
        const bool flushed = ::fsync(fd_) == 0;
        const bool closed = ::close(fd_) == 0;
        fd_ = -1;
        if (!flushed || !closed)
            throw RuntimeFailure("cannot write " + shownPath(target.string()) + ": " + std::strerror(errno));
        if (overwrite) {
            if (::rename(path_.c_str(), target.c_str()) != 0)
                throw RuntimeFailure("cannot write " + shownPath(target.string()) + ": " +
                                     std::strerror(errno));
            committed_ = true; // renamed: nothing left to remove
            unregisterTemporaryFile();
            return true;
        }
        // linked: the destructor removes the temporary name, the target keeps the data
        if (::link(path_.c_str(), target.c_str()) == 0)
            return true;
        if (errno == EEXIST)
            return false;
        throw RuntimeFailure("cannot write " + shownPath(target.string()) + ": " + std::strerror(errno));
    }

private:
    void keepModeOf(const std::filesystem::path& target)
    {
        // lstat: a link is replaced, not written through, so its target's mode is not this
        // file's; the new file takes the umask's, as a new one does
        struct stat existing {};
        if (::lstat(target.c_str(), &existing) == 0 && S_ISREG(existing.st_mode))
            ::fchmod(fd_, existing.st_mode & kPermissionBits);
    }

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
        throw RuntimeFailure("cannot encode " + shownPath(path.string()));
    return file.commit(path, overwrite);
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
