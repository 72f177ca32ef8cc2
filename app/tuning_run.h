// raycaster --tune-only: the launch shape measured for the device, scene and size the other
// flags name, and kept in the launch cache; nothing rendered, nothing written but the cache.
// The window runs it in the background on first use (viewer/background_tuning.h).
#pragma once

#include "app/command_line.h"

#include <iosfwd>

namespace rc {

// Logs the device and the tuning's timings. A stop and continue (SIGSTOP, SIGCONT) makes it
// time the frame it was timing again. Throws RuntimeFailure where it gave up (paused too
// often, or no candidate built and ran) or where the choice could not be kept.
void runTuneOnly(const CommandLine& options, std::ostream& log);

} // namespace rc
