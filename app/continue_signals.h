// Whether this process has been stopped and continued (SIGSTOP, SIGCONT) since it last
// asked: the viewer stops its background tuning while it renders, and a frame the tuning
// timed across a stop is timed again (TuningPauses).
//
// SIGCONT is blocked rather than handled, so a continue interrupts no system call (a handler
// would make the driver's sleeps and polls return EINTR); the signal waits, pending, until
// count() takes it. Make one before any other thread starts (before OpenCL), so that every
// thread inherits the block.
#pragma once

namespace rc {

class ContinueSignals {
public:
    ContinueSignals();  // blocks SIGCONT in this thread, and so in the threads it starts
    ~ContinueSignals(); // unblocks it, dropping any pending one
    ContinueSignals(const ContinueSignals&) = delete;
    ContinueSignals& operator=(const ContinueSignals&) = delete;

    // Continues seen so far (several between two calls count as one).
    unsigned count();

private:
    unsigned seen_ = 0;
};

} // namespace rc
