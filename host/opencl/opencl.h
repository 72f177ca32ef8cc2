// The one place the OpenCL C++ bindings are configured and included.
// Debian's opencl.hpp rejects MINIMUM 120 with TARGET >= 200, hence 110 / 120.
#pragma once

#ifndef CL_HPP_TARGET_OPENCL_VERSION
#define CL_HPP_TARGET_OPENCL_VERSION 120
#endif
#ifndef CL_HPP_MINIMUM_OPENCL_VERSION
#define CL_HPP_MINIMUM_OPENCL_VERSION 110
#endif
#define CL_HPP_ENABLE_EXCEPTIONS
#include <CL/opencl.hpp>

#include <string>

namespace rc {

// "CL_OUT_OF_RESOURCES (-5)" for an OpenCL status code.
std::string clStatusName(cl_int status);

// A one-line explanation of a failed OpenCL call.
std::string describeClError(const cl::Error& error);

} // namespace rc
