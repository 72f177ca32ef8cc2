#include "host/opencl/opencl.h"

#include <string>

namespace rc {

std::string clStatusName(cl_int status)
{
    const char* name = "unknown OpenCL status";
    switch (status) {
#define RC_STATUS(code)                                                                            \
    case code:                                                                                     \
        name = #code;                                                                              \
        break;
        RC_STATUS(CL_DEVICE_NOT_FOUND)
        RC_STATUS(CL_DEVICE_NOT_AVAILABLE)
        RC_STATUS(CL_COMPILER_NOT_AVAILABLE)
        RC_STATUS(CL_MEM_OBJECT_ALLOCATION_FAILURE)
        RC_STATUS(CL_OUT_OF_RESOURCES)
        RC_STATUS(CL_OUT_OF_HOST_MEMORY)
        RC_STATUS(CL_BUILD_PROGRAM_FAILURE)
        RC_STATUS(CL_INVALID_VALUE)
        RC_STATUS(CL_INVALID_DEVICE_TYPE)
        RC_STATUS(CL_INVALID_PLATFORM)
        RC_STATUS(CL_INVALID_DEVICE)
        RC_STATUS(CL_INVALID_CONTEXT)
        RC_STATUS(CL_INVALID_COMMAND_QUEUE)
        RC_STATUS(CL_INVALID_MEM_OBJECT)
        RC_STATUS(CL_INVALID_BUILD_OPTIONS)
        RC_STATUS(CL_INVALID_PROGRAM)
        RC_STATUS(CL_INVALID_PROGRAM_EXECUTABLE)
        RC_STATUS(CL_INVALID_KERNEL_NAME)
        RC_STATUS(CL_INVALID_KERNEL_ARGS)
        RC_STATUS(CL_INVALID_ARG_VALUE)
        RC_STATUS(CL_INVALID_ARG_SIZE)
        RC_STATUS(CL_INVALID_WORK_DIMENSION)
        RC_STATUS(CL_INVALID_WORK_GROUP_SIZE)
        RC_STATUS(CL_INVALID_WORK_ITEM_SIZE)
        RC_STATUS(CL_INVALID_GLOBAL_WORK_SIZE)
        RC_STATUS(CL_INVALID_BUFFER_SIZE)
        RC_STATUS(CL_INVALID_OPERATION)
#undef RC_STATUS
    case -1001: // CL_PLATFORM_NOT_FOUND_KHR, from the ICD loader
        name = "CL_PLATFORM_NOT_FOUND_KHR";
        break;
    default:
        break;
    }
    return std::string(name) + " (" + std::to_string(status) + ")";
}

std::string describeClError(const cl::Error& error)
{
    return std::string("OpenCL call ") + error.what() + " failed with " + clStatusName(error.err());
}

} // namespace rc
