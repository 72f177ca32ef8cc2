#include "viewer/aspect_camera.h"

namespace rc {

namespace {

struct Edge {
    Vec3 left, right;
};

// The edge widened (scale > 1) or narrowed about its midpoint.
Edge scaledAboutMidpoint(Edge edge, double scale)
{
    const Vec3 mid = 0.5 * (edge.left + edge.right);
    return {mid + scale * (edge.left - mid), mid + scale * (edge.right - mid)};
}

} // namespace

bool sameAspect(int width_a, int height_a, int width_b, int height_b)
{
    return static_cast<long long>(width_a) * height_b == static_cast<long long>(width_b) * height_a;
}

Camera cameraForAspect(const Camera& camera, int reference_width, int reference_height, int width,
                       int height)
{
    if (sameAspect(width, height, reference_width, reference_height))
        return camera;
    const double scale = (double(width) * reference_height) / (double(height) * reference_width);
    const Edge bottom = scaledAboutMidpoint({camera.lower_left, camera.lower_right}, scale);
    const Edge top = scaledAboutMidpoint({camera.upper_left, camera.upper_right}, scale);
    Camera fitted = camera;
    fitted.lower_left = bottom.left;
    fitted.lower_right = bottom.right;
    fitted.upper_left = top.left;
    fitted.upper_right = top.right;
    return fitted;
}

} // namespace rc
