// The background helper process: its exit status and output, pausing, the lowest priority,
// a bounded output, a program that cannot run, and that stopping it leaves no process
// behind, paused or not. Also the SIGCONT count a paused --tune-only run keeps.
#include "app/background_process.h"
#include "app/continue_signals.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace rc {
namespace {

using namespace std::chrono_literals;
constexpr auto kPatience = 20s; // for a shell to start and exit on a loaded machine
const std::filesystem::path kShell = "/bin/sh";

ProcessExit waitForExit(BackgroundProcess& process)
{
    const auto deadline = std::chrono::steady_clock::now() + kPatience;
    while (std::chrono::steady_clock::now() < deadline) {
        if (std::optional<ProcessExit> exit = process.poll())
            return *exit;
        std::this_thread::sleep_for(10ms);
    }
    ADD_FAILURE() << "process " << process.pid() << " did not exit";
    return {-1, {}};
}

// Field `index` (1-based, as proc(5) counts) of /proc/PID/stat; empty once it is gone.
std::string statField(pid_t pid, int index)
{
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto after_name = text.rfind(')'); // the name may hold spaces
    if (after_name == std::string::npos)
        return {};
    std::istringstream fields(text.substr(after_name + 2));
    std::string field;
    for (int i = 3; i <= index && fields >> field; ++i) {
    }
    return field;
}

bool waitForState(pid_t pid, const std::string& state)
{
    const auto deadline = std::chrono::steady_clock::now() + kPatience;
    while (std::chrono::steady_clock::now() < deadline) {
        if (statField(pid, 3) == state)
            return true;
        std::this_thread::sleep_for(5ms);
    }
    return false;
}

bool gone(pid_t pid)
{
    return ::kill(pid, 0) != 0 && errno == ESRCH;
}

// Gone, or dead and waiting to be reaped by whoever adopted it (a container's first process
// may never reap).
bool ended(pid_t pid)
{
    return gone(pid) || statField(pid, 3) == "Z";
}

TEST(BackgroundProcess, GivesItsStatusAndOutput)
{
    BackgroundProcess process(kShell, {"-c", "echo out; echo err >&2; exit 3"});
    const ProcessExit exit = waitForExit(process);
    EXPECT_EQ(exit.status, 3);
    EXPECT_EQ(exit.output, "out\nerr\n");
    EXPECT_EQ(process.poll(), std::nullopt) << "the exit is given once";
}

TEST(BackgroundProcess, RunsAtTheLowestPriority)
{
    BackgroundProcess process(kShell, {"-c", "sleep 30"});
    const pid_t pid = process.pid();
    ASSERT_TRUE(waitForState(pid, "S"));
    EXPECT_EQ(statField(pid, 19), "19") << "nice";
    process.stop();
    EXPECT_TRUE(gone(pid));
}

// The window system's sockets and the like must not stay open in the helper: a descriptor
// this process holds without close-on-exec is not among the shell's.
TEST(BackgroundProcess, InheritsNoDescriptorButItsInputAndOutput)
{
    const int held = ::open("/dev/null", O_RDONLY);
    ASSERT_GT(held, 2);
    BackgroundProcess process(kShell, {"-c", "ls /proc/$$/fd; true"});
    const ProcessExit exit = waitForExit(process);
    ::close(held);
    EXPECT_EQ(exit.status, 0);
    EXPECT_EQ(exit.output, "0\n1\n2\n");
}

TEST(BackgroundProcess, PausesAndResumes)
{
    BackgroundProcess process(kShell, {"-c", "while :; do :; done"});
    const pid_t pid = process.pid();
    process.pause();
    EXPECT_TRUE(process.paused());
    EXPECT_TRUE(waitForState(pid, "T"));
    process.resume();
    EXPECT_FALSE(process.paused());
    EXPECT_TRUE(waitForState(pid, "R"));
}

TEST(BackgroundProcess, StoppingLeavesNoProcessPausedOrNot)
{
    for (const bool pause : {false, true}) {
        pid_t pid = 0;
        {
            BackgroundProcess process(kShell, {"-c", "sleep 30"});
            pid = process.pid();
            if (pause)
                process.pause();
        } // the destructor stops it
        EXPECT_TRUE(gone(pid)) << (pause ? "paused" : "running");
    }
}

TEST(BackgroundProcess, KillsWhatIgnoresTermination)
{
    BackgroundProcess process(kShell, {"-c", "trap '' TERM; echo ready; sleep 30"});
    const pid_t pid = process.pid();
    const auto deadline = std::chrono::steady_clock::now() + kPatience;
    while (process.outputSoFar().find("ready") == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
        ASSERT_EQ(process.poll(), std::nullopt) << "the shell ended early";
        std::this_thread::sleep_for(5ms);
    }
    ASSERT_NE(process.outputSoFar().find("ready"), std::string::npos); // its trap is set
    const auto start = std::chrono::steady_clock::now();
    process.stop();
    const auto took = std::chrono::steady_clock::now() - start;
    EXPECT_TRUE(gone(pid));
    EXPECT_GE(took, std::chrono::milliseconds(kStopGraceMilliseconds)) << "ended by SIGTERM?";
    EXPECT_LT(took, std::chrono::milliseconds(kStopGraceMilliseconds) + kPatience);
}

// The end of the output is what says how a program ended: that part is kept.
TEST(BackgroundProcess, KeepsTheEndOfALongOutputAndNeverBlocksIt)
{
    BackgroundProcess process(kShell, {"-c", "head -c 1000000 /dev/zero; echo; echo last line"});
    const ProcessExit exit = waitForExit(process);
    EXPECT_EQ(exit.status, 0);
    EXPECT_EQ(exit.output.size(), kMaxKeptOutput);
    EXPECT_EQ(exit.output.substr(exit.output.size() - 11), "\nlast line\n");
}

// Whatever the program starts is signalled with it: stopping it leaves no grandchild.
TEST(BackgroundProcess, StoppingEndsWhatTheProgramStarted)
{
    BackgroundProcess process(kShell, {"-c", "sleep 30 & echo $!; wait"});
    const auto deadline = std::chrono::steady_clock::now() + kPatience;
    while (process.outputSoFar().find('\n') == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
        ASSERT_EQ(process.poll(), std::nullopt);
        std::this_thread::sleep_for(5ms);
    }
    const pid_t grandchild = pid_t(std::stol(process.outputSoFar()));
    process.stop();
    // killed with the group; give its end a moment
    const auto reaped_by = std::chrono::steady_clock::now() + kPatience;
    while (!ended(grandchild) && std::chrono::steady_clock::now() < reaped_by)
        std::this_thread::sleep_for(10ms);
    EXPECT_TRUE(ended(grandchild));
}

TEST(BackgroundProcess, AProgramThatCannotRunExits127)
{
    BackgroundProcess process("/nonexistent/program", {});
    EXPECT_EQ(waitForExit(process).status, 127);
}

// A continue is seen once, however many came since the last look, and not again.
TEST(ContinueSignals, SeesEachContinueOnce)
{
    ContinueSignals continues;
    EXPECT_EQ(continues.count(), 0u);
    ::raise(SIGCONT);
    EXPECT_EQ(continues.count(), 1u);
    EXPECT_EQ(continues.count(), 1u);
    ::raise(SIGCONT);
    ::raise(SIGCONT);
    EXPECT_EQ(continues.count(), 2u);
}

} // namespace
} // namespace rc
