#include "host/image/temporary_file.h"

#include "host/errors.h"
#include "host/image/signal_cleanup.h"
#include "host/message_text.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace rc {

namespace {

constexpr mode_t kNewFileMode = 0666; // less the umask, like any file the user creates
// What a replaced file keeps: read, write and execute bits, never setuid, setgid or sticky
// (an image is no program, and the run may be root's).
constexpr mode_t kPermissionBits = 0777;
constexpr int kTemporaryRandomChars = 8;
constexpr int kTemporaryNameAttempts = 100;

// " (in folder /abs/path)" for a relative target, so a message names where it was.
std::string folderNote(const std::filesystem::path& target)
{
    if (target.is_absolute())
        return "";
    std::error_code ec;
    const auto folder = std::filesystem::absolute(target, ec).lexically_normal().parent_path();
    return ec ? "" : " (in folder " + shownPath(folder.string()) + ")";
}

} // namespace

TemporaryFile::TemporaryFile(const std::filesystem::path& target) : TemporaryFile(target, true) {}

TemporaryFile::TemporaryFile(const std::filesystem::path& target, bool throwing)
    : target_(target), folder_(target.has_parent_path() ? target.parent_path() : "."),
      target_name_(target.filename().string()), throwing_(throwing)
{
    open();
}

std::optional<std::string> TemporaryFile::creationProblem(const std::filesystem::path& target)
{
    const TemporaryFile probe(target, false);
    if (probe.open_error_ == 0)
        return std::nullopt;
    return std::strerror(probe.open_error_);
}

void TemporaryFile::open()
{
    folder_fd_ = ::open(folder_.c_str(), O_DIRECTORY | O_RDONLY | O_CLOEXEC);
    if (folder_fd_ < 0) {
        openFailed(errno);
        return;
    }
    // the umask applies to kNewFileMode, as for any file the user creates
    fd_ = ::openat(folder_fd_, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, kNewFileMode);
    if (fd_ < 0) // no O_TMPFILE in this kernel or file system (EISDIR, EOPNOTSUPP): a named one
        openNamed();
}

void TemporaryFile::openFailed(int error)
{
    if (throwing_)
        fail(error);
    open_error_ = error;
}

void TemporaryFile::openNamed()
{
    for (int attempt = 0; fd_ < 0 && attempt < kTemporaryNameAttempts; ++attempt) {
        const std::string name = freshName();
        // Registered before it exists: a signal between openat() creating the file and a
        // later registration left it behind. A name that turns out to be taken (EEXIST:
        // one in 36^8) is someone else's, and is unregistered at once.
        registerTemporaryFile(folder_ / name);
        fd_ = ::openat(folder_fd_, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC,
                       kNewFileMode);
        if (fd_ >= 0) {
            temporary_name_ = name;
            return;
        }
        const int error = errno;
        unregisterTemporaryFile();
        if (error != EEXIST) {
            openFailed(error);
            return;
        }
    }
    openFailed(EEXIST);
}

TemporaryFile::~TemporaryFile()
{
    if (fd_ >= 0)
        ::close(fd_);
    if (!temporary_name_.empty())
        ::unlinkat(folder_fd_, temporary_name_.c_str(), 0);
    unregisterTemporaryFile();
    if (folder_fd_ >= 0)
        ::close(folder_fd_);
}

void TemporaryFile::append(const void* data, int size)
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

bool TemporaryFile::commit(bool overwrite)
{
    if (failed_)
        fail(error_);
    if (overwrite)
        keepModeOfTarget();
    if (::fsync(fd_) != 0)
        fail(errno);
    if (!overwrite) {
        // a named temporary keeps its name until the destructor removes it
        if (giveName(target_name_))
            return true;
        if (errno == EEXIST)
            return false;
        fail(errno);
    }
    // Replacing: the file gets a name of its own first, then is renamed over the target.
    // For an unnamed file the moment between the two is the only one in which a signal
    // must find the cleanup handler to leave nothing behind.
    std::string name = temporary_name_;
    for (int attempt = 0; name.empty() && attempt < kTemporaryNameAttempts; ++attempt) {
        const std::string candidate = freshName();
        registerTemporaryFile(folder_ / candidate);
        if (giveName(candidate)) {
            name = candidate;
            break;
        }
        const int error = errno;
        unregisterTemporaryFile();
        if (error != EEXIST)
            fail(error);
    }
    if (name.empty())
        fail(EEXIST);
    if (::renameat(folder_fd_, name.c_str(), folder_fd_, target_name_.c_str()) != 0) {
        const int error = errno;
        ::unlinkat(folder_fd_, name.c_str(), 0);
        unregisterTemporaryFile();
        temporary_name_.clear();
        fail(error);
    }
    unregisterTemporaryFile();
    temporary_name_.clear(); // renamed: nothing left to remove
    return true;
}

bool TemporaryFile::giveName(const std::string& name)
{
    if (!temporary_name_.empty())
        return ::linkat(folder_fd_, temporary_name_.c_str(), folder_fd_, name.c_str(), 0) == 0;
    // An unnamed file is linked through its /proc entry (any user); AT_EMPTY_PATH, where
    // /proc is not mounted, needs CAP_DAC_READ_SEARCH.
    const std::string own = "/proc/self/fd/" + std::to_string(fd_);
    if (::linkat(AT_FDCWD, own.c_str(), folder_fd_, name.c_str(), AT_SYMLINK_FOLLOW) == 0)
        return true;
    if (errno != ENOENT)
        return false;
    return ::linkat(fd_, "", folder_fd_, name.c_str(), AT_EMPTY_PATH) == 0;
}

// ".raycaster-XXXXXXXX.tmp", whatever the target's length, so a target name of up to
// NAME_MAX bytes still works.
std::string TemporaryFile::freshName() const
{
    static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    static std::mt19937_64 generator{std::random_device{}()};
    std::string name = ".raycaster-";
    for (int i = 0; i < kTemporaryRandomChars; ++i)
        name += kAlphabet[generator() % (sizeof kAlphabet - 1)];
    return name + ".tmp";
}

// lstat's view (AT_SYMLINK_NOFOLLOW): a link is replaced, not written through, so its
// target's mode is not this file's; the new file then has the umask's, as a new one does.
void TemporaryFile::keepModeOfTarget()
{
    struct stat existing {};
    if (::fstatat(folder_fd_, target_name_.c_str(), &existing, AT_SYMLINK_NOFOLLOW) == 0 &&
        S_ISREG(existing.st_mode))
        ::fchmod(fd_, existing.st_mode & kPermissionBits);
}

void TemporaryFile::fail(int error) const
{
    throw RuntimeFailure("cannot write " + shownPath(target_.string()) + folderNote(target_) +
                         ": " + std::strerror(error));
}

} // namespace rc
