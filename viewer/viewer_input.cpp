#include "viewer/viewer_input.h"

#include <optional>

namespace rc {

namespace {

constexpr int kDragButton = GLFW_MOUSE_BUTTON_RIGHT;
constexpr int kOrbitButton = GLFW_MOUSE_BUTTON_LEFT; // with shift: pan
constexpr int kPanButton = GLFW_MOUSE_BUTTON_MIDDLE;

ViewerInput& inputOf(GLFWwindow* window)
{
    return *static_cast<ViewerInput*>(glfwGetWindowUserPointer(window));
}

// A travel key's direction in the camera's axes (right, up, forward), if it is one.
std::optional<Vec3> travelOf(int key)
{
    switch (key) {
    case GLFW_KEY_RIGHT:
        return Vec3{1, 0, 0};
    case GLFW_KEY_LEFT:
        return Vec3{-1, 0, 0};
    case GLFW_KEY_PAGE_UP:
        return Vec3{0, 1, 0};
    case GLFW_KEY_PAGE_DOWN:
        return Vec3{0, -1, 0};
    case GLFW_KEY_UP:
        return Vec3{0, 0, 1};
    case GLFW_KEY_DOWN:
        return Vec3{0, 0, -1};
    default:
        return std::nullopt;
    }
}

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/)
{
    ViewerInput& input = inputOf(window);
    if (const std::optional<Vec3> along = travelOf(key); along && action != GLFW_RELEASE) {
        if (input.camera.travel(*along)) // held keys repeat
            input.camera_changed = true;
        return;
    }
    if (action != GLFW_PRESS)
        return; // held keys do not repeat saves
    switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_S:
        ++input.saves_requested;
        break;
    case GLFW_KEY_R:
        input.camera.goHome();
        input.camera_changed = true;
        break;
    default:
        break;
    }
}

// The cursor where the event stream has it: a button press is placed there, in event
// order, rather than where the pointer is by the time the press is processed.
std::array<double, 2> cursorOf(GLFWwindow* window, ViewerInput& input)
{
    if (!input.cursor) {
        std::array<double, 2> now{};
        glfwGetCursorPos(window, &now[0], &now[1]); // no motion seen yet: ask the server
        input.cursor = now;
    }
    return *input.cursor;
}

Size windowSizeOf(GLFWwindow* window)
{
    Size size;
    glfwGetWindowSize(window, &size.width, &size.height); // the cursor's units
    return size;
}

void onMouseButton(GLFWwindow* window, int button, int action, int mods)
{
    ViewerInput& input = inputOf(window);
    if (button == kDragButton) {
        if (action == GLFW_PRESS) {
            const auto [x, y] = cursorOf(window, input);
            input.drag.press(x, y);
        } else if (action == GLFW_RELEASE) {
            input.drag.release();
        }
        return;
    }
    if (button != kOrbitButton && button != kPanButton)
        return;
    if (action == GLFW_RELEASE) {
        if (const std::optional<std::size_t> clicked = input.camera.release())
            input.picked_sphere = clicked;
        return;
    }
    if (action != GLFW_PRESS)
        return;
    const bool pan = button == kPanButton || (mods & GLFW_MOD_SHIFT) != 0;
    const auto [x, y] = cursorOf(window, input);
    input.camera.press(pan ? CameraDrag::Pan : CameraDrag::Orbit, x, y, windowSizeOf(window));
}

void onScroll(GLFWwindow* window, double /*x_offset*/, double y_offset)
{
    ViewerInput& input = inputOf(window);
    if (input.camera.dolly(y_offset))
        input.camera_changed = true;
}

void onCursorMove(GLFWwindow* window, double x, double y)
{
    ViewerInput& input = inputOf(window);
    input.cursor = {x, y};
    const Size size = windowSizeOf(window); // the cursor's units, not the framebuffer's
    if (input.camera.moveTo(x, y, size))
        input.camera_changed = true;
    if (!input.drag.moveTo(x, y, size.width, size.height))
        return;
    input.material_changed = true;
    if (!input.changed_at)
        input.changed_at = std::chrono::steady_clock::now();
}

void onRefresh(GLFWwindow* window)
{
    inputOf(window).needs_redraw = true;
}

} // namespace

void attachInput(GLFWwindow* window, ViewerInput& input)
{
    glfwSetWindowUserPointer(window, &input);
    glfwSetKeyCallback(window, onKey);
    glfwSetMouseButtonCallback(window, onMouseButton);
    glfwSetCursorPosCallback(window, onCursorMove);
    glfwSetScrollCallback(window, onScroll);
    glfwSetWindowRefreshCallback(window, onRefresh);
}

} // namespace rc
