#include "viewer/frame_saving.h"

#include "host/errors.h"
#include "host/message_text.h"

#include <ostream>

namespace rc {

namespace {

constexpr const char* kSavedFramePrefix = "raycaster";

} // namespace

bool saveFrame(const Image& image, std::ostream& out, std::ostream& log)
{
    try {
        const auto path = writeNumberedImage(".", kSavedFramePrefix, image);
        out << shownPath(path.string()) << std::endl; // flushed: a script may be waiting for the name
        return true;
    } catch (const RuntimeFailure& e) {
        log << "raycaster: error: " << e.what() << std::endl;
        return false;
    }
}

} // namespace rc
