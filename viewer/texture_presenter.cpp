#include "viewer/texture_presenter.h"

#include "host/errors.h"

#include <string>

namespace rc {

namespace {

constexpr int kBlitGlVersion = 30; // epoxy's encoding of OpenGL 3.0

void requireBlit()
{
    if (epoxy_gl_version() < kBlitGlVersion && !epoxy_has_gl_extension("GL_ARB_framebuffer_object"))
        throw RuntimeFailure(std::string("the OpenGL driver (") +
                             reinterpret_cast<const char*>(glGetString(GL_RENDERER)) +
                             ") has no framebuffer blit (needs GL 3.0); use --headless");
}

void checkGl(const char* what)
{
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR)
        throw RuntimeFailure(std::string("OpenGL failed to ") + what + " (GL error " +
                             std::to_string(error) + ")");
}

} // namespace

TexturePresenter::TexturePresenter()
{
    requireBlit();
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenFramebuffers(1, &framebuffer_);
    checkGl("create the frame texture");
}

TexturePresenter::~TexturePresenter()
{
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &texture_);
}

void TexturePresenter::upload(const Image& image)
{
    upload(image, {0, 0, image.width, image.height});
}

void TexturePresenter::upload(const Image& image, const PixelRect& changed)
{
    if (changed.empty() && Size{image.width, image.height} == size_)
        return;
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, kBytesPerPixel);
    const Size size{image.width, image.height};
    const bool resized = size != size_;
    if (resized) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.width, size.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, nullptr);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_,
                               0);
        if (glCheckFramebufferStatus(GL_READ_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw RuntimeFailure("OpenGL cannot read from a " + std::to_string(size.width) + "x" +
                                 std::to_string(size.height) + " frame texture");
        size_ = size;
    }
    // Only the rows and columns that changed; a new texture size takes everything.
    const PixelRect rect = resized ? PixelRect{0, 0, size.width, size.height} : changed;
    glPixelStorei(GL_UNPACK_ROW_LENGTH, size.width);
    glTexSubImage2D(GL_TEXTURE_2D, 0, rect.x0, rect.y0, rect.width(), rect.height(), GL_RGBA,
                    GL_UNSIGNED_BYTE, image.pixel(rect.x0, rect.y0));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    checkGl("upload the frame");
}

void TexturePresenter::draw(Size framebuffer) const
{
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glViewport(0, 0, framebuffer.width, framebuffer.height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (size_.empty())
        return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBlitFramebuffer(0, 0, size_.width, size_.height, 0, 0, framebuffer.width, framebuffer.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    checkGl("draw the frame");
}

} // namespace rc
