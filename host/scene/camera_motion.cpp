#include "host/scene/camera_motion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace rc {

namespace {

// The rotation of `v` by `angle` about the unit `axis` (Rodrigues' formula).
Vec3 rotated(Vec3 v, Vec3 axis, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return c * v + s * cross(axis, v) + ((1 - c) * dot(axis, v)) * axis;
}

Vec3 rotatedAbout(Vec3 p, Vec3 pivot, Vec3 axis, double angle)
{
    return pivot + rotated(p - pivot, axis, angle);
}

template <class Move> Camera eachPoint(const Camera& c, Move move)
{
    return {move(c.eye), move(c.lower_left), move(c.upper_left), move(c.lower_right),
            move(c.upper_right)};
}

// The shortest text that reads back as `x` (std::to_chars' round-trip guarantee).
std::string number(double x)
{
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, x).ptr;
    return std::string(text, end);
}

std::string vector(Vec3 v)
{
    return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]";
}

} // namespace

CameraAxes cameraAxes(const Camera& c)
{
    const Vec3 right = normalize(c.lower_right - c.lower_left);
    const Vec3 side = c.upper_left - c.lower_left;
    const Vec3 up = normalize(side - dot(side, right) * right);
    return {right, up, normalize(viewportCentre(c) - c.eye)};
}

Vec3 viewportCentre(const Camera& c)
{
    return 0.25 * (c.lower_left + c.upper_left + c.lower_right + c.upper_right);
}

Camera orbit(const Camera& c, Vec3 pivot, Vec3 vertical, double yaw, double pitch)
{
    // A positive turn about +vertical carries the eye, behind the pivot, to the right; one
    // about +right carries it down.
    const Camera turned =
        eachPoint(c, [&](Vec3 p) { return rotatedAbout(p, pivot, vertical, yaw); });
    const Vec3 right = cameraAxes(turned).right;
    return eachPoint(turned, [&](Vec3 p) { return rotatedAbout(p, pivot, right, -pitch); });
}

Camera travel(const Camera& c, Vec3 offset)
{
    const CameraAxes a = cameraAxes(c);
    const Vec3 step = offset.x * a.right + offset.y * a.up + offset.z * a.forward;
    return eachPoint(c, [&](Vec3 p) { return p + step; });
}

Camera dolly(const Camera& c, Vec3 target, double share, double least)
{
    const Vec3 to_target = target - c.eye;
    const double distance = length(to_target);
    const Vec3 along = distance > 0 ? (1.0 / distance) * to_target : cameraAxes(c).forward;
    const double step = std::copysign(std::max(std::abs(share) * distance, least), share);
    const Vec3 move = step * along;
    return eachPoint(c, [&](Vec3 p) { return p + move; });
}

std::string cameraJson(const Camera& c)
{
    return "{\"eye\": " + vector(c.eye) + ", \"viewport\": {\"ll\": " + vector(c.lower_left) +
           ", \"ul\": " + vector(c.upper_left) + ", \"lr\": " + vector(c.lower_right) +
           ", \"ur\": " + vector(c.upper_right) + "}}";
}

} // namespace rc
