#include "host/opencl/cache_entry.h"

#include "host/message_text.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rc {

namespace {

// Closes the descriptor it holds when it goes.
class OpenedFile {
public:
    explicit OpenedFile(int descriptor) : descriptor_(descriptor) {}
    ~OpenedFile()
    {
        if (descriptor_ >= 0)
            ::close(descriptor_);
    }
    OpenedFile(const OpenedFile&) = delete;
    OpenedFile& operator=(const OpenedFile&) = delete;
    int get() const { return descriptor_; }

private:
    int descriptor_;
};

std::string whyNotOpened(int error)
{
    if (error == ELOOP)
        return "it is a symbolic link";
    return std::strerror(error);
}

} // namespace

CacheEntryRead readCacheEntry(const std::filesystem::path& path, std::size_t limit)
{
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
    const OpenedFile file(::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC));
    if (file.get() < 0)
        return {std::nullopt, errno == ENOENT ? "" : whyNotOpened(errno)};
    struct stat status {};
    if (::fstat(file.get(), &status) != 0)
        return {std::nullopt, std::strerror(errno)};
    if (!S_ISREG(status.st_mode))
        return {std::nullopt, "it is not a regular file"};
    const auto size = std::size_t(status.st_size);
    if (size > limit)
        return {std::nullopt, "it is " + std::to_string(size) + " bytes; allowed: at most " +
                                  std::to_string(limit)};
    std::string bytes(size, '\0');
    std::size_t done = 0;
    while (done < size) {
        const ssize_t got = ::read(file.get(), bytes.data() + done, size - done);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            return {std::nullopt, std::strerror(errno)};
        if (got == 0) // shortened while read: a miss like any damaged entry
            return {std::nullopt, ""};
        done += std::size_t(got);
    }
    return {std::move(bytes), ""};
}

std::string cacheEntryNote(const std::filesystem::path& path, const std::string& problem)
{
    return "note: cache entry " + quotedPath(path.string()) + " is not used (" + problem + ")";
}

} // namespace rc
