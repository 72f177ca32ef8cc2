// Shows an rc::Image in the current OpenGL context: uploaded into a texture, then blitted from
// a framebuffer object that holds the texture onto the window. No shader, no vertex state:
// glBlitFramebuffer (GL 3.0 or ARB_framebuffer_object) works alike in Mesa's llvmpipe under
// Xvfb and on real drivers.
#pragma once

#include "host/image/image.h"
#include "host/render/pixel_rect.h"
#include "viewer/frame_size.h"
#include "viewer/gl.h"

namespace rc {

class TexturePresenter {
public:
    // Needs a current context; throws RuntimeFailure when it cannot blit framebuffers.
    TexturePresenter();
    ~TexturePresenter();
    TexturePresenter(const TexturePresenter&) = delete;
    TexturePresenter& operator=(const TexturePresenter&) = delete;

    // Rows bottom-up RGBA8, as OpenGL wants them: no flip.
    void upload(const Image& image);
    // Only `changed` of it (the rest is as last uploaded); all of it after a resize.
    void upload(const Image& image, const PixelRect& changed);

    // Clears the window's back buffer and draws the last upload over all of it: 1:1 when the
    // sizes agree, stretched for the moment a resize has not been rendered yet.
    void draw(Size framebuffer) const;

private:
    GLuint texture_ = 0;
    GLuint framebuffer_ = 0;
    Size size_;
};

} // namespace rc
