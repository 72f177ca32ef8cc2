#include "viewer/glfw_window.h"

#include "host/errors.h"

namespace rc {

namespace {

constexpr int kSwapInterval = 1; // wait for vertical sync where there is one: no tearing

std::string lastGlfwError()
{
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

} // namespace

void throwNoWindow()
{
    throw RuntimeFailure("cannot open a window (no display?): " + lastGlfwError() +
                         "; use --headless to render to a file");
}

GlfwLibrary::GlfwLibrary()
{
    if (glfwInit() != GLFW_TRUE)
        throwNoWindow();
}

GlfwLibrary::~GlfwLibrary()
{
    glfwTerminate();
}

Window::Window(const GlfwLibrary&, Size size, const std::string& title)
{
    // No version hint: the driver's default (compatibility) context, which on Mesa is its
    // newest; the presenter checks for the one feature it needs.
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    window_ = glfwCreateWindow(size.width, size.height, title.c_str(), nullptr, nullptr);
    if (!window_)
        throwNoWindow();
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(kSwapInterval);
}

Window::~Window()
{
    glfwDestroyWindow(window_);
}

Size Window::framebufferSize() const
{
    Size size;
    glfwGetFramebufferSize(window_, &size.width, &size.height);
    return size;
}

} // namespace rc
