#include "viewer/fitted_renderer.h"

#include "viewer/aspect_camera.h"

namespace rc {

FittedRenderer::FittedRenderer(const cl::Device& device, const Scene& scene,
                               const RendererOptions& options, Size reference)
    : scene_(scene), reference_(reference), fitted_(reference), renderer_(device, scene, options)
{
}

void FittedRenderer::setEditedSphereMaterial(MaterialValues material)
{
    renderer_.setEditedSphereMaterial(material.ksm, material.ksp);
}

void FittedRenderer::setCamera(const Camera& camera)
{
    scene_.camera = camera;
    renderer_.setCamera(cameraFor(fitted_));
}

Camera FittedRenderer::cameraFor(Size size) const
{
    return cameraForAspect(scene_.camera, reference_.width, reference_.height, size.width,
                           size.height);
}

void FittedRenderer::fitTo(Size size)
{
    if (sameAspect(size.width, size.height, fitted_.width, fitted_.height))
        return;
    fitted_ = size;
    renderer_.setCamera(cameraFor(fitted_));
}

void FittedRenderer::render(Size size, Image& out)
{
    fitTo(size);
    renderer_.render(size.width, size.height, out);
}

} // namespace rc

namespace rc {

PixelRect FittedRenderer::renderChanges(Size size, Image& out)
{
    fitTo(size);
    return renderer_.renderChanges(size.width, size.height, out);
}

} // namespace rc
