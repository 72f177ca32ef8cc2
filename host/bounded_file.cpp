#include "host/bounded_file.h"

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rc {

namespace {

constexpr std::size_t kChunk = 64 * 1024;

// Closes a file descriptor when it goes out of scope.
class FileDescriptor {
public:
    explicit FileDescriptor(int descriptor) : fd_(descriptor) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }
    int get() const { return fd_; }

private:
    int fd_;
};

BoundedFile refused(FileRefusal refusal, std::uintmax_t size = 0, int error = 0)
{
    return {std::nullopt, refusal, size, error};
}

BoundedFile openFailure(int error, Links links)
{
    if (error == ENOENT)
        return refused(FileRefusal::Missing, 0, error);
    if (error == ELOOP && links == Links::Refuse)
        return refused(FileRefusal::Link, 0, error);
    return refused(FileRefusal::Unreadable, 0, error);
}

} // namespace

BoundedFile readBoundedFile(const std::filesystem::path& path, std::size_t limit, Links links)
{
    const int flags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | (links == Links::Refuse ? O_NOFOLLOW : 0);
    const FileDescriptor file(::open(path.c_str(), flags));
    if (file.get() < 0)
        return openFailure(errno, links);
    struct stat status {};
    if (::fstat(file.get(), &status) != 0)
        return refused(FileRefusal::Unreadable, 0, errno);
    if (S_ISDIR(status.st_mode))
        return refused(FileRefusal::Folder);
    if (!S_ISREG(status.st_mode))
        return refused(FileRefusal::NotRegular);
    if (std::uintmax_t(status.st_size) > limit)
        return refused(FileRefusal::TooLarge, std::uintmax_t(status.st_size));
    // To the end, not to st_size; one byte past the bound tells a file that grew beyond it.
    std::string bytes;
    std::size_t have = 0;
    while (true) {
        bytes.resize(std::min(have + kChunk, limit + 1));
        const ssize_t n = ::read(file.get(), bytes.data() + have, bytes.size() - have);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return refused(FileRefusal::Unreadable, 0, errno);
        if (n == 0)
            break;
        have += std::size_t(n);
        if (have > limit)
            return refused(FileRefusal::TooLarge, limit);
    }
    bytes.resize(have);
    return {std::move(bytes), FileRefusal::None, have, 0};
}

} // namespace rc
