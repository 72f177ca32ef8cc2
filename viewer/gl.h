// OpenGL through libepoxy, then GLFW without its own GL header: include this, never the two
// headers directly, so the order cannot go wrong.
#pragma once

#include <epoxy/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
