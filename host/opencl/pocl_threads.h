// PoCL's worker threads, one per core, pinned to their cores (POCL_AFFINITY=1) unless the
// user chose otherwise. Unpinned, after the idle between two drag events the threads woke
// up sharing one core about as often as not: a 1920x1080 drag frame took 1.55 against
// 0.92 to 1.05 ms pinned (the kernel alone, 25 ms between frames), and the viewer's drag
// frames 7 to 15% less (docs/performance.md). Frames rendered back to back do not change.
#pragma once

namespace rc {

// Sets POCL_AFFINITY to 1 where it is not set. Call it before the first OpenCL call of
// the process (PoCL reads it once, when it starts); it changes nothing for other runtimes.
void pinPoclThreadsUnlessChosen();

} // namespace rc
