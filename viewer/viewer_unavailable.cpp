// Built with RAYCASTER_BUILD_VIEWER=OFF: the window is not there.
#include "viewer/viewer.h"

#include "host/errors.h"

namespace rc {

void runViewer(const CommandLine&, std::ostream&, std::ostream&)
{
    throw RuntimeFailure("this raycaster was built without the viewer; use --headless");
}

} // namespace rc
