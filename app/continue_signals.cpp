#include "app/continue_signals.h"

#include <csignal>
#include <ctime>
#include <pthread.h>

namespace rc {

namespace {

sigset_t continueOnly()
{
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGCONT);
    return set;
}

// Takes a pending SIGCONT, if there is one, without waiting.
bool takePending()
{
    const sigset_t set = continueOnly();
    const timespec no_wait{};
    return ::sigtimedwait(&set, nullptr, &no_wait) == SIGCONT;
}

} // namespace

ContinueSignals::ContinueSignals()
{
    const sigset_t set = continueOnly();
    ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

ContinueSignals::~ContinueSignals()
{
    while (takePending()) {
    }
    const sigset_t set = continueOnly();
    ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

unsigned ContinueSignals::count()
{
    while (takePending())
        ++seen_;
    return seen_;
}

} // namespace rc
