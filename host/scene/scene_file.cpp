#include "host/scene/scene_file.h"

#include "host/errors.h"
#include "host/message_text.h"
#include "host/scene/checked_scene_reader.h"
#include "host/scene/fast_scene_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace rc {

namespace {

// Closes a file descriptor when it goes out of scope.
struct FileDescriptor {
    int fd;
    explicit FileDescriptor(int descriptor) : fd(descriptor) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() { ::close(fd); }
};

// A read that cannot block or grow without bound: only regular files (a FIFO or a device
// would block forever or never end), opened without waiting for a writer, at most
// kMaxSceneFileBytes.
std::string readSceneText(const std::filesystem::path& path)
{
    const std::string name = "--scene " + shownPath(path.string());
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw UsageError(name + " cannot be read: " + std::strerror(errno));
    const FileDescriptor file{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        throw UsageError(name + " cannot be read: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw UsageError(name + " is a folder; allowed: a JSON file");
    if (!S_ISREG(st.st_mode))
        throw UsageError(
            name + " is not a regular file (a FIFO, socket or device); allowed: " + "a JSON file");
    if (std::uintmax_t(st.st_size) > kMaxSceneFileBytes)
        throw UsageError(name + " is " + std::to_string(st.st_size) + " bytes; allowed: at most " +
                         std::to_string(kMaxSceneFileBytes) + " (64 MiB)");
    // To the end, not to st_size: a procfs file says 0 bytes and has content. One byte past
    // the bound tells a file that grew beyond it while read.
    constexpr std::size_t kChunk = 64 * 1024;
    std::string text;
    std::size_t have = 0;
    while (true) {
        text.resize(std::min(have + kChunk, kMaxSceneFileBytes + 1));
        const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw UsageError(name + " cannot be read: " + std::strerror(errno));
        if (n == 0)
            break;
        have += std::size_t(n);
        if (have > kMaxSceneFileBytes)
            throw UsageError(name + " is over " + std::to_string(kMaxSceneFileBytes) +
                             " bytes; allowed: at most " + std::to_string(kMaxSceneFileBytes) +
                             " (64 MiB)");
    }
    text.resize(have);
    return text;
}

} // namespace

SceneFile parseSceneFile(const std::string& text, const std::string& origin)
{
    std::optional<SceneFile> file = readSceneFast(text);
    if (!file) // refused, or beyond simdjson: the checked reader accepts it or says why
        file = readSceneChecked(text, origin);
    validateScene(file->scene, origin);
    return std::move(*file);
}

SceneFile loadSceneFile(const std::filesystem::path& path)
{
    return parseSceneFile(readSceneText(path), shownPath(path.string()));
}

} // namespace rc
