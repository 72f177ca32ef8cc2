// PoCL's worker threads, one per core, pinned to their cores (POCL_AFFINITY=1) unless the
// user chose otherwise. Unpinned, a frame rendered after an idle, as between two drag
// events, was slow: at 1920x1080 a drag frame's kernel took 1.26 to 1.48 ms with 25 ms between
// frames, against 0.86 to 0.87 ms pinned (render_bench drag_after_idle). At 4K two unpinned
// threads after an idle did little better than one thread rendering back to back, which
// suggests they were rescheduled onto one core. The viewer's drag frames took 7 to 15%
// less pinned (docs/performance.md); frames rendered back to back did not change.
#pragma once

namespace rc {

// Sets POCL_AFFINITY to 1 where it is not set. Call it before the first OpenCL call of
// the process (PoCL reads it once, when it starts); it changes nothing for other runtimes.
void pinPoclThreadsUnlessChosen();

} // namespace rc
