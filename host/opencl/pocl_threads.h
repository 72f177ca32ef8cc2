// PoCL's worker threads, one per core, pinned to their cores (POCL_AFFINITY=1) unless the
// user chose otherwise. Unpinned, a frame rendered after an idle, as between two drag
// events, is slow: the threads come back as if rescheduled onto one core (render_bench
// drag_after_idle). Pinned, the viewer's drag frames are faster, and frames rendered back to
// back are the same (docs/performance.md, *The viewer*).
#pragma once

namespace rc {

// Sets POCL_AFFINITY to 1 where it is not set. Call it before the first OpenCL call of
// the process (PoCL reads it once, when it starts); it changes nothing for other runtimes.
void pinPoclThreadsUnlessChosen();

} // namespace rc
