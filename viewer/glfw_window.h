// GLFW's lifetime and one window with a current OpenGL context.
#pragma once

#include "viewer/frame_size.h"
#include "viewer/gl.h"

#include <string>

namespace rc {

// glfwInit / glfwTerminate. Throws RuntimeFailure ("cannot open a window (no display?) ...")
// when GLFW cannot start, which on X11 means no display.
class GlfwLibrary {
public:
    GlfwLibrary();
    ~GlfwLibrary();
    GlfwLibrary(const GlfwLibrary&) = delete;
    GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

// A resizable window whose OpenGL context is current on this thread from construction on.
class Window {
public:
    Window(const GlfwLibrary& library, Size size, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    bool shouldClose() const { return glfwWindowShouldClose(window_) != 0; }
    void setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
    void swapBuffers() { glfwSwapBuffers(window_); }
    Size framebufferSize() const;

private:
    GLFWwindow* window_ = nullptr;
};

// The failure for a missing display, with GLFW's own words when it has any.
[[noreturn]] void throwNoWindow();

} // namespace rc
