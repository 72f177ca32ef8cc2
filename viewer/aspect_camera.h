// Keeping the spheres round when the window's shape changes.
#pragma once

#include "host/scene/scene.h"

namespace rc {

// The camera for a width x height frame. At the reference size's aspect ratio it is `camera`
// itself, unchanged to the bit (so the viewer's first frame equals --headless's). Otherwise the
// viewport keeps its vertical extent and its horizontal extent is scaled about the viewport's
// vertical centre line, so a pixel covers the same angle as at the reference size.
Camera cameraForAspect(const Camera& camera, int reference_width, int reference_height, int width,
                       int height);

// Whether two frame sizes have the same aspect ratio (exactly, in integers).
bool sameAspect(int width_a, int height_a, int width_b, int height_b);

} // namespace rc
