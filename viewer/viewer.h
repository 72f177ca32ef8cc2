// The interactive window: the kernel's frame on screen, right-drag edits the edited sphere, s
// saves.
#pragma once

#include "app/command_line.h"

#include <iosfwd>

namespace rc {

// Runs until the window is closed (Esc, q, the close button). Saved paths go to `out`,
// the device line to `log`. Throws RuntimeFailure when there is no display.
void runViewer(const CommandLine& options, std::ostream& out, std::ostream& log);

} // namespace rc
