#include "app/resume_count.h"

#include <atomic>
#include <csignal>

namespace rc {

namespace {

// Signal handlers have nowhere else to write: the one counter, lock-free.
std::atomic<unsigned> g_resumes{0};
static_assert(std::atomic<unsigned>::is_always_lock_free, "the handler needs a lock-free count");

extern "C" void countResume(int)
{
    g_resumes.fetch_add(1, std::memory_order_relaxed);
}

} // namespace

void countResumes()
{
    static const bool installed = [] {
        struct sigaction action {};
        action.sa_handler = countResume;
        action.sa_flags = SA_RESTART; // OpenCL's waits and the file writes carry on
        sigemptyset(&action.sa_mask);
        return ::sigaction(SIGCONT, &action, nullptr) == 0;
    }();
    (void)installed;
}

unsigned resumesSoFar()
{
    return g_resumes.load(std::memory_order_relaxed);
}

} // namespace rc
