// `raycaster --headless`: render frames, report their time, write the last one.
#pragma once

#include "app/command_line.h"

#include <iosfwd>

namespace rc {

// Logs the device and timings to `log`, the written path to `out`. Throws UsageError /
// RuntimeFailure; writes nothing unless every frame rendered.
void runHeadless(const CommandLine& options, std::ostream& out, std::ostream& log);

} // namespace rc
