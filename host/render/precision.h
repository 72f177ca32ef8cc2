// How the kernel computes: what the user asks for (--precision) and what the kernel is
// built with.
#pragma once

#include <string>

namespace rc {

// --precision
enum class Precision {
    Precise,    // float with the well-conditioned forms; fp64 where the scene is beyond float
    Fast,       // textbook roots, fewer Newton steps
    Double,     // fp64 throughout, where the device has it
    FloatFloat, // float, with every sphere on the float-float path (to measure it)
};

// What a program is built with.
enum class KernelArithmetic {
    Float,
    FastFloat,
    Double,
};

// The extended path of a precise float kernel (kernels/extended_real.cl): the arithmetic
// of the spheres the conditioning model flags. Values match RC_EXTENDED_*.
enum class ExtendedPath {
    None = 0,
    FloatFloat = 1, // pairs of floats: any device
    Fp64 = 2,       // where the device has fp64
};

// Which spheres take the extended path.
enum class ExtendedSpheres {
    BeyondFloat, // those the conditioning model flags, per camera and image size
    Every,       // all of them (--precision float-float)
};

std::string arithmeticName(KernelArithmetic a);
std::string extendedPathName(ExtendedPath p);

} // namespace rc
