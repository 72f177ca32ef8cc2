// The kernel's frames at whatever size the window has, without stretching the spheres.
//
// A window whose aspect ratio differs from the reference size gets the widened or narrowed
// camera (viewer/aspect_camera.h) through Renderer::setCamera: one small buffer write, no
// rebuild, and only when the aspect ratio changes.
#pragma once

#include "host/image/image.h"
#include "host/opencl/device.h"
#include "host/render/renderer.h"
#include "host/scene/scene.h"
#include "viewer/drag_mapping.h"
#include "viewer/frame_size.h"

namespace rc {

class FittedRenderer {
public:
    // `reference` is the size at which the scene's own viewport is used.
    FittedRenderer(const cl::Device& device, const Scene& scene, const RendererOptions& options,
                   Size reference);

    void setEditedSphereMaterial(MaterialValues material);
    // The scene's camera from now on, at the reference size's shape (the window's camera
    // moves): a small buffer write and new tile lists, no rebuild.
    void setCamera(const Camera& camera);
    // The camera a frame of `size` renders with: the scene's, fitted to that shape.
    Camera cameraFor(Size size) const;
    void render(Size size, Image& out);
    // Renderer::renderChanges at this size: only the edited sphere's tiles after a drag.
    PixelRect renderChanges(Size size, Image& out);

    const Renderer& renderer() const { return renderer_; }

private:
    void fitTo(Size size);

    Scene scene_;
    Size reference_;
    Size fitted_; // the size whose aspect ratio the renderer's camera has
    Renderer renderer_;
};

} // namespace rc
