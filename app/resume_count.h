// How many times this process has been continued after a stop (SIGCONT): the viewer stops
// its background tuning while it renders, and a frame the tuning timed across a stop is
// timed again (TuningPauses).
#pragma once

namespace rc {

// Installs the counting handler (once).
void countResumes();

unsigned resumesSoFar();

} // namespace rc
