// Moving the camera through the scene as a rigid body: the eye and the four viewport corners
// turn and travel together, so the viewport keeps its shape and its size and place relative
// to the eye (each move is a rotation or a translation in double, applied to all five
// points). The directions come from the camera itself: `right` along the viewport's bottom
// edge, `up` along its left edge made orthogonal to it, `forward` from the eye to the
// viewport's centre.
#pragma once

#include "host/scene/scene.h"

#include <string>

namespace rc {

struct CameraAxes {
    Vec3 right, up, forward; // unit vectors; right and up orthogonal
};

CameraAxes cameraAxes(const Camera& c);

// The viewport's centre: the mean of its four corners.
Vec3 viewportCentre(const Camera& c);

// Turns the camera about `pivot` as a turntable: by `yaw` radians about the unit `vertical`
// (the scene's own camera's up, so that no roll builds up), then by `pitch` about the
// camera's right axis. Positive yaw carries the eye to the right around the pivot and
// positive pitch carries it up. A pivot at the eye turns the view in place.
Camera orbit(const Camera& c, Vec3 pivot, Vec3 vertical, double yaw, double pitch);

// Moves the camera by `offset`, given in its own axes (right, up, forward).
Camera travel(const Camera& c, Vec3 offset);

// Moves the camera towards `target` by `share` of its distance from the eye (negative:
// away); the step is never shorter than `least`, so a dolly passes through the target
// instead of stopping short of it.
Camera dolly(const Camera& c, Vec3 target, double share, double least);

// The camera as a scene file's "camera" object, each number printed so that reading it
// back gives the same double.
std::string cameraJson(const Camera& c);

} // namespace rc
