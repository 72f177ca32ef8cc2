#include "viewer/viewer_input.h"

namespace rc {

namespace {

constexpr int kDragButton = GLFW_MOUSE_BUTTON_RIGHT;

ViewerInput& inputOf(GLFWwindow* window)
{
    return *static_cast<ViewerInput*>(glfwGetWindowUserPointer(window));
}

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/)
{
    if (action != GLFW_PRESS)
        return; // held keys do not repeat saves
    switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_S:
        ++inputOf(window).saves_requested;
        break;
    default:
        break;
    }
}

void onMouseButton(GLFWwindow* window, int button, int action, int /*mods*/)
{
    if (button != kDragButton)
        return;
    ViewerInput& input = inputOf(window);
    if (action == GLFW_PRESS) {
        if (!input.cursor) {
            std::array<double, 2> now{};
            glfwGetCursorPos(window, &now[0], &now[1]); // no motion seen yet: ask the server
            input.cursor = now;
        }
        input.drag.press((*input.cursor)[0], (*input.cursor)[1]);
    } else if (action == GLFW_RELEASE) {
        input.drag.release();
    }
}

void onCursorMove(GLFWwindow* window, double x, double y)
{
    ViewerInput& input = inputOf(window);
    input.cursor = {x, y};
    int width = 0, height = 0;
    glfwGetWindowSize(window, &width, &height); // the cursor's units, not the framebuffer's
    if (!input.drag.moveTo(x, y, width, height))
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
    glfwSetWindowRefreshCallback(window, onRefresh);
}

} // namespace rc
