#include "host/image/signal_cleanup.h"

#include <atomic>
#include <climits>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace rc {

namespace {

constexpr int kCleanedSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// Written only while `g_registered` is false, read by the handler only while it is true.
char g_temporary_path[PATH_MAX];
std::atomic<bool> g_registered{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the handler needs a lock-free flag");

extern "C" void removeTemporaryAndDie(int signal_number)
{
    if (g_registered.exchange(false))
        ::unlink(g_temporary_path);
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number); // delivered when this handler returns, since it is blocked now
}

void installFor(int signal_number)
{
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler == SIG_IGN)
        return; // nohup and background shells ask for the signal to be ignored: keep that
    struct sigaction action {};
    action.sa_handler = removeTemporaryAndDie;
    sigfillset(&action.sa_mask); // no second cleaned signal runs the handler re-entrantly
    ::sigaction(signal_number, &action, nullptr);
}

} // namespace

void installSignalCleanup()
{
    static const bool installed = [] {
        for (int s : kCleanedSignals)
            installFor(s);
        return true;
    }();
    (void)installed;
}

void registerTemporaryFile(const std::filesystem::path& path)
{
    g_registered.store(false);
    const std::string& name = path.native();
    if (name.size() >= sizeof g_temporary_path)
        return;
    std::memcpy(g_temporary_path, name.c_str(), name.size() + 1);
    g_registered.store(true);
}

void unregisterTemporaryFile()
{
    g_registered.store(false);
}

} // namespace rc
