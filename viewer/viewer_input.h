// What the user did since the last loop iteration, collected by GLFW's callbacks: the window
// holds a pointer to this object (glfwSetWindowUserPointer), so no state is global.
#pragma once

#include "viewer/camera_control.h"
#include "viewer/drag_mapping.h"
#include "viewer/gl.h"

#include <array>
#include <chrono>
#include <cstddef>
#include <optional>

namespace rc {

struct ViewerInput {
    ViewerInput(MaterialValues start, const Scene& scene, Size reference)
        : drag(start), camera(scene, reference)
    {
    }

    MaterialDrag drag;
    CameraControl camera;
    bool camera_changed = false; // since the last frame was rendered
    // The cursor as the last motion event had it: a button press is placed there, in event
    // order, rather than where the pointer is by the time the press is processed.
    std::optional<std::array<double, 2>> cursor;
    bool material_changed = false; // since the last frame was rendered
    // When the first not yet rendered drag change came in: for the drag-to-frame latency.
    std::optional<std::chrono::steady_clock::time_point> changed_at;
    // The sphere a left click (no motion between press and release) was over, until taken:
    // the viewer makes it the edited one.
    std::optional<std::size_t> picked_sphere;
    int saves_requested = 0;
    bool needs_redraw = false; // the window system lost the window's content
};

// Points `window`'s callbacks at `input`, which must outlive the window's event processing.
// Right button: the material drag; left: orbit (with shift: pan), a click without motion
// picks the edited sphere; middle: pan; the wheel:
// dolly; arrows, Page Up/Down: travel; r: the starting camera; s: save; Esc or q: close.
// Keys are GLFW's (US-layout) key codes.
void attachInput(GLFWwindow* window, ViewerInput& input);

} // namespace rc
