#include "app/background_process.h"

#include "host/errors.h"

#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace rc {

namespace {

constexpr int kLowestPriority = 19;    // nice
constexpr int kCannotExecute = 127;    // the shell's status for a command not run
constexpr int kSignalStatusBase = 128; // status of a program ended by a signal
constexpr std::size_t kReadChunk = 4096;
constexpr auto kStopPollInterval = std::chrono::milliseconds(10);
constexpr int kDescriptorsClosedWithoutCloseRange = 1024;

// `fd` moved to a descriptor above stderr (close-on-exec), so that the child's dup2 onto
// stdout and stderr never meets it there: a parent started with those closed gets its
// pipe at 1 or 2.
int aboveStandardStreams(int fd)
{
    if (fd > STDERR_FILENO)
        return fd;
    const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
    ::close(fd);
    return moved;
}

// In the child, between fork and exec: async-signal-safe calls only.
[[noreturn]] void becomeProgram(const char* program, char* const argv[], int output_fd,
                                pid_t parent)
{
    ::prctl(PR_SET_PDEATHSIG, SIGKILL); // when the forking thread ends: the viewer's main thread
    if (::getppid() != parent)          // the parent died before the line above
        ::_exit(kCannotExecute);
    ::setpgid(0, 0); // its own process group: the terminal's Ctrl-Z and fg do not reach it
    ::setpriority(PRIO_PROCESS, 0, kLowestPriority);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd < 0 || ::dup2(null_fd, STDIN_FILENO) < 0 || ::dup2(output_fd, STDOUT_FILENO) < 0 ||
        ::dup2(output_fd, STDERR_FILENO) < 0)
        ::_exit(kCannotExecute);
    // the window system's sockets, the pipe itself (close_range needs Linux 5.9)
    if (::close_range(STDERR_FILENO + 1, ~0U, 0) != 0)
        for (int fd = STDERR_FILENO + 1; fd < kDescriptorsClosedWithoutCloseRange; ++fd)
            ::close(fd);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execv(program, argv);
    ::_exit(kCannotExecute);
}

} // namespace

BackgroundProcess::BackgroundProcess(const std::filesystem::path& program,
                                     const std::vector<std::string>& arguments)
{
    // Everything the child needs is made before fork: it may only call async-signal-safe
    // functions, since this process has other threads (OpenCL's, the window system's).
    const std::string path = program.string();
    std::vector<std::string> words{path};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);

    std::array<int, 2> pipe_fds{};
    if (::pipe2(pipe_fds.data(), O_CLOEXEC) != 0)
        throw RuntimeFailure(std::string("cannot make a pipe for ") + path + ": " +
                             std::strerror(errno));
    for (int& fd : pipe_fds)
        fd = aboveStandardStreams(fd);
    if (pipe_fds[0] < 0 || pipe_fds[1] < 0) {
        for (const int fd : pipe_fds)
            if (fd >= 0)
                ::close(fd);
        throw RuntimeFailure("cannot place the pipe for " + path + ": " + std::strerror(errno));
    }
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0)
        becomeProgram(path.c_str(), argv.data(), pipe_fds[1], parent);
    const int fork_error = errno;
    if (pid_ > 0)
        ::setpgid(pid_, pid_); // as the child does, so that no signal below can miss the group
    ::close(pipe_fds[1]);
    if (pid_ < 0) {
        ::close(pipe_fds[0]);
        throw RuntimeFailure("cannot start " + path + ": " + std::strerror(fork_error));
    }
    output_fd_ = pipe_fds[0];
    ::fcntl(output_fd_, F_SETFL, O_NONBLOCK);
}

BackgroundProcess::~BackgroundProcess()
{
    stop();
    if (output_fd_ >= 0)
        ::close(output_fd_);
}

// The program and whatever it started (its own process group, made before it ran), or the
// program alone in the moment before it made the group.
bool BackgroundProcess::signalGroup(int signal_number) const
{
    return ::kill(-pid_, signal_number) == 0 || ::kill(pid_, signal_number) == 0;
}

void BackgroundProcess::pause()
{
    if (pid_ > 0 && !paused_ && signalGroup(SIGSTOP))
        paused_ = true;
}

void BackgroundProcess::resume()
{
    if (pid_ > 0 && paused_ && signalGroup(SIGCONT))
        paused_ = false;
}

void BackgroundProcess::readOutput()
{
    std::array<char, kReadChunk> chunk{};
    while (output_fd_ >= 0) {
        const ssize_t got = ::read(output_fd_, chunk.data(), chunk.size());
        if (got > 0) {
            output_.append(chunk.data(), std::size_t(got));
            if (output_.size() > kMaxKeptOutput) // the end says how it ended: keep that
                output_.erase(0, output_.size() - kMaxKeptOutput);
        } else if (got < 0 && errno == EINTR) {
            continue;
        } else {
            return; // nothing more now (EAGAIN), or the end: every writer has gone
        }
    }
}

// The exit status once the child has ended (waiting for it if `wait`), and it is reaped.
std::optional<int> BackgroundProcess::reap(bool wait)
{
    if (pid_ <= 0)
        return std::nullopt;
    int status = 0;
    pid_t got = 0;
    do
        got = ::waitpid(pid_, &status, wait ? 0 : WNOHANG);
    while (got < 0 && errno == EINTR);
    if (got == 0)
        return std::nullopt;
    pid_ = -1;
    if (got < 0)
        return kCannotExecute; // not our child any more: nothing to report but failure
    return WIFEXITED(status) ? WEXITSTATUS(status) : kSignalStatusBase + WTERMSIG(status);
}

std::optional<ProcessExit> BackgroundProcess::poll()
{
    readOutput();
    const std::optional<int> status = reap(false);
    if (!status)
        return std::nullopt;
    readOutput(); // what it wrote just before it ended
    return ProcessExit{*status, std::move(output_)};
}

void BackgroundProcess::stop()
{
    if (pid_ <= 0)
        return;
    signalGroup(SIGTERM);
    signalGroup(SIGCONT); // a paused program takes its SIGTERM only once continued
    paused_ = false;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(kStopGraceMilliseconds);
    while (std::chrono::steady_clock::now() < deadline) {
        readOutput(); // it may be blocked writing
        if (reap(false))
            return;
        std::this_thread::sleep_for(kStopPollInterval);
    }
    signalGroup(SIGKILL);
    reap(true);
}

} // namespace rc
