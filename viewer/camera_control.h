// The window's camera moves, from the user's input to a camera (host/scene/camera_motion.h):
// a left-drag orbits about a pivot (the surface under the cursor at the press, else the
// view's target), a middle- or shift+left-drag pans so that the pivot's depth follows the
// cursor, the wheel dollies towards the view's target (the surface under the view's centre,
// else the point of the view's axis at the depth of the spheres' bounding box's centre), the arrow
// keys and Page Up/Down travel, and `r` returns to the starting camera exactly. A left press
// and release without motion between them is a click, which names the sphere under it. Pure
// arithmetic over the scene and the window's size, no window: GLFW's callbacks feed it window
// coordinates (y down).
#pragma once

#include "host/scene/camera_motion.h"
#include "host/scene/scene.h"
#include "viewer/frame_size.h"

#include <cstddef>
#include <optional>

namespace rc {

enum class CameraDrag { Orbit, Pan };

// A drag across the window's height turns the view by this much.
inline constexpr double kOrbitRadiansPerWindowHeight = 3.141592653589793;
// One wheel step dollies by this share of the distance to the view's target, and one key
// press travels by this share of it.
inline constexpr double kDollySharePerStep = 0.1;
inline constexpr double kMostDollyShare = 0.5; // however many steps arrive at once
inline constexpr double kTravelSharePerStep = 0.05;
// The shortest dolly or travel step, as a share of the scene's extent (so a camera at its
// target, or inside a sphere, still moves).
inline constexpr double kLeastStepShare = 1e-3;
// A move that would take the eye farther than this many extents from the scene's centre
// (or twice as far as the starting eye, if that is farther) is not taken: steps grow with
// the distance, and held keys would otherwise run it out of float's range, then double's.
inline constexpr double kFarthestExtents = 1e4;

class CameraControl {
public:
    // Starts at the scene's camera; `reference` is the size at which that camera's viewport
    // is the window's (viewer/aspect_camera.h fits it to other shapes).
    CameraControl(const Scene& scene, Size reference);

    // A drag's press, motion and release in window units; moveTo returns whether the camera
    // moved.
    void press(CameraDrag kind, double x, double y, Size window);
    bool moveTo(double x, double y, Size window);
    // Ends the drag; returns the sphere under the cursor (an index into the scene's spheres)
    // where it was an orbit's press that did not move: a click.
    std::optional<std::size_t> release();
    bool dragging() const { return drag_.has_value(); }

    // Positive: towards the target. Each returns whether the camera moved.
    bool dolly(double wheel_steps);
    bool travel(Vec3 steps);           // key presses along right, up, forward
    void goHome() { camera_ = home_; } // the starting camera, to the bit

    // At the reference size's shape, as a scene file's camera is.
    const Camera& camera() const { return camera_; }

private:
    struct Drag {
        CameraDrag kind;
        Vec3 pivot;
        double x, y;                        // the cursor where the camera last moved to
        std::optional<std::size_t> pressed; // the sphere under the press
        bool moved = false;                 // the cursor moved since the press
    };

    // A point of a sphere's surface, and which sphere.
    struct Surface {
        Vec3 point;
        std::size_t sphere;
    };

    // The first surface along the eye's ray through `through`, and through window point
    // (x, y) of the frame at this camera.
    std::optional<Surface> surfaceAlong(Vec3 through) const;
    std::optional<Surface> surfaceUnder(double x, double y, Size window) const;
    Vec3 viewTarget() const;
    double leastStep() const;
    // Takes `next` where it stays within reach (kFarthestExtents); returns whether it did.
    bool take(const Camera& next);

    const Scene& scene_;
    Size reference_;
    Camera home_, camera_;
    Vec3 vertical_;     // the starting camera's up: the turntable's axis
    Vec3 scene_centre_; // of the spheres' bounding box
    double extent_;     // its diagonal
    double farthest_;   // from the scene's centre, for the eye
    std::optional<Drag> drag_;
};

} // namespace rc
