#include "viewer/camera_control.h"

#include "host/reference/reference.h"
#include "viewer/aspect_camera.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace rc {

namespace {

// The spheres' bounding box: its centre and its diagonal.
struct Bounds {
    Vec3 centre;
    double diagonal = 1;
};

Bounds boundsOf(const std::vector<Sphere>& spheres)
{
    if (spheres.empty())
        return {};
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    for (const Sphere& s : spheres) {
        lo = {std::min(lo.x, s.center.x - s.radius), std::min(lo.y, s.center.y - s.radius),
              std::min(lo.z, s.center.z - s.radius)};
        hi = {std::max(hi.x, s.center.x + s.radius), std::max(hi.y, s.center.y + s.radius),
              std::max(hi.z, s.center.z + s.radius)};
    }
    return {0.5 * (lo + hi), length(hi - lo)};
}

// The point of the parallelogram viewport at window point (x, y) of a window `window` big.
Vec3 viewportPoint(const Camera& c, double x, double y, Size window)
{
    const double u = x / window.width, v = 1.0 - y / window.height;
    return c.lower_left + u * (c.lower_right - c.lower_left) + v * (c.upper_left - c.lower_left);
}

} // namespace

CameraControl::CameraControl(const Scene& scene, Size reference)
    : scene_(scene), reference_(reference), home_(scene.camera), camera_(scene.camera),
      vertical_(cameraAxes(scene.camera).up)
{
    const Bounds bounds = boundsOf(scene.spheres);
    scene_centre_ = bounds.centre;
    extent_ = bounds.diagonal;
    farthest_ = std::max(kFarthestExtents * extent_, 2 * length(home_.eye - scene_centre_));
}

std::optional<CameraControl::Surface> CameraControl::surfaceAlong(Vec3 through) const
{
    const Vec3 d = through - camera_.eye;
    const std::optional<RayHit> hit = referenceIntersect(scene_, camera_.eye, d);
    if (!hit)
        return std::nullopt;
    return Surface{camera_.eye + hit->t * d, hit->sphere};
}

std::optional<CameraControl::Surface> CameraControl::surfaceUnder(double x, double y,
                                                                  Size window) const
{
    if (window.empty())
        return std::nullopt;
    const Camera seen =
        cameraForAspect(camera_, reference_.width, reference_.height, window.width, window.height);
    return surfaceAlong(viewportPoint(seen, x, y, window));
}

Vec3 CameraControl::viewTarget() const
{
    const Vec3 centre = viewportCentre(camera_);
    if (const std::optional<Surface> surface = surfaceAlong(centre))
        return surface->point;
    // nothing there: the view's axis at the scene's depth, or at the viewport's if the
    // scene's centre lies nearer than that or behind the eye
    const Vec3 forward = cameraAxes(camera_).forward;
    const double depth =
        std::max(dot(scene_centre_ - camera_.eye, forward), length(centre - camera_.eye));
    return camera_.eye + depth * forward;
}

double CameraControl::leastStep() const
{
    return kLeastStepShare * extent_;
}

bool CameraControl::take(const Camera& next)
{
    if (!(length(next.eye - scene_centre_) <= farthest_)) // NaN too
        return false;
    camera_ = next;
    return true;
}

void CameraControl::press(CameraDrag kind, double x, double y, Size window)
{
    const std::optional<Surface> under = surfaceUnder(x, y, window);
    const Vec3 pivot = under ? under->point : viewTarget();
    drag_ = Drag{kind, pivot, x, y, under ? std::optional(under->sphere) : std::nullopt};
}

std::optional<std::size_t> CameraControl::release()
{
    const std::optional<Drag> ended = std::exchange(drag_, std::nullopt);
    if (!ended || ended->kind != CameraDrag::Orbit || ended->moved)
        return std::nullopt;
    return ended->pressed;
}

bool CameraControl::moveTo(double x, double y, Size window)
{
    if (!drag_ || window.empty() || (x == drag_->x && y == drag_->y))
        return false;
    const double dx = x - drag_->x, dy = y - drag_->y;
    drag_->moved = true;
    drag_->x = x;
    drag_->y = y;
    if (drag_->kind == CameraDrag::Orbit) {
        const double per_unit = kOrbitRadiansPerWindowHeight / window.height;
        // the scene follows the cursor: a drag to the right carries the eye to the left
        return take(orbit(camera_, drag_->pivot, vertical_, -dx * per_unit, dy * per_unit));
    }
    // the pivot's depth stays under the cursor: the viewport's height spans the window's at
    // the viewport's depth, and scales with the depth
    const CameraAxes axes = cameraAxes(camera_);
    const double viewport_depth = dot(viewportCentre(camera_) - camera_.eye, axes.forward);
    const double pivot_depth = dot(drag_->pivot - camera_.eye, axes.forward);
    const double depth_ratio = pivot_depth > 0 ? pivot_depth / viewport_depth : 1.0;
    const double per_unit =
        length(camera_.upper_left - camera_.lower_left) / window.height * depth_ratio;
    return take(rc::travel(camera_, {-dx * per_unit, dy * per_unit, 0}));
}

bool CameraControl::dolly(double wheel_steps)
{
    const double share =
        std::clamp(kDollySharePerStep * wheel_steps, -kMostDollyShare, kMostDollyShare);
    return share != 0 && take(rc::dolly(camera_, viewTarget(), share, leastStep()));
}

bool CameraControl::travel(Vec3 steps)
{
    const double step =
        std::max(kTravelSharePerStep * length(viewTarget() - camera_.eye), leastStep());
    return take(rc::travel(camera_, step * steps));
}

} // namespace rc
