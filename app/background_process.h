// A helper program run beside this one at the lowest CPU priority, which this one can pause
// while it needs the processor itself and which never outlives it: the viewer's background
// launch tuning (raycaster --tune-only). Linux only (prctl's parent-death signal).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace rc {

// The most of the program's output (stdout and stderr together) that is kept, its last
// part; the rest is read and dropped, so the program never blocks on a full pipe.
inline constexpr std::size_t kMaxKeptOutput = 64 * 1024;
// How long stop() lets the program end on SIGTERM (raycaster's signal cleanup removes an
// image it was writing; a cache entry cut short stays under its .partial- name, which the
// program cache sweeps by age) before it is killed.
inline constexpr int kStopGraceMilliseconds = 2000;

struct ProcessExit {
    int status = 0;     // the exit status, or 128 + the signal that ended it
    std::string output; // at most kMaxKeptOutput of stdout and stderr
};

class BackgroundProcess {
public:
    // Starts `program` with `arguments` (argv[1..]) at nice 19 in a process group of its own
    // (signals below go to the group), its stdout and stderr into a pipe read by poll(), no
    // other descriptor inherited, and SIGKILL if this process dies.
    // A program that cannot be executed exits 127. Throws RuntimeFailure where no process
    // can be made.
    BackgroundProcess(const std::filesystem::path& program,
                      const std::vector<std::string>& arguments);
    ~BackgroundProcess(); // stop()
    BackgroundProcess(const BackgroundProcess&) = delete;
    BackgroundProcess& operator=(const BackgroundProcess&) = delete;

    pid_t pid() const { return pid_; }
    bool paused() const { return paused_; }
    void pause();  // SIGSTOP, while running and not paused
    void resume(); // SIGCONT, while paused

    // Reads what the program wrote so far; once it has exited, its exit (once).
    std::optional<ProcessExit> poll();
    const std::string& outputSoFar() const { return output_; } // as of the last poll()

    // Ends the program if it still runs (SIGTERM, and SIGKILL after kStopGraceMilliseconds)
    // and reaps it. Nothing is returned: what it was doing is abandoned.
    void stop();

private:
    void readOutput();
    bool signalGroup(int signal_number) const;
    std::optional<int> reap(bool wait);

    pid_t pid_ = -1;     // -1 once reaped
    int output_fd_ = -1; // the pipe's reading end
    bool paused_ = false;
    std::string output_;
};

} // namespace rc
