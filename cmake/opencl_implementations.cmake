# The OpenCL implementations besides the system's default that the kernel tests also run
# on, each registered through an ICD folder of its own (OCL_ICD_VENDORS names it for
# those tests only), so that nothing changes any other program's default device:
#   rusticl  Mesa's rusticl on llvmpipe (Debian mesa-opencl-icd, libclc-15); no fp64.
#            It lists no device unless RUSTICL_ENABLE names a driver.
#   intel    Intel's CPU runtime (PyPI opencl-rt, in the project's .venv: ci/setup-opencl-rt.sh)
#   pocl     PoCL alone (Debian pocl-opencl-icd), for the benchmarks' side-by-side runs
# Sets RAYCASTER_OPENCL_IMPLEMENTATIONS (names), RAYCASTER_OPENCL_ENV_<name> (the ICD
# folder) and RAYCASTER_OPENCL_SWITCH_<name> (RUSTICL_ENABLE, set or unset).
set(RAYCASTER_OPENCL_IMPLEMENTATIONS "")
set(RAYCASTER_VENDOR_FOLDERS ${CMAKE_BINARY_DIR}/opencl-vendors)

# `switch` is one ENVIRONMENT_MODIFICATION (gtest_discover_tests takes one value per
# property): rusticl's driver choice, or its removal for the others. The fourth argument
# names the cache variable that found `library`, forgotten if the library is gone.
function(raycaster_opencl_implementation name library switch)
  if(NOT EXISTS "${library}") # found at an earlier configure, removed since
    unset(${ARGV3} CACHE)
    return()
  endif()
  set(folder ${RAYCASTER_VENDOR_FOLDERS}/${name})
  file(MAKE_DIRECTORY ${folder})
  file(WRITE ${folder}/${name}.icd "${library}\n")
  set(RAYCASTER_OPENCL_IMPLEMENTATIONS ${RAYCASTER_OPENCL_IMPLEMENTATIONS} ${name} PARENT_SCOPE)
  set(RAYCASTER_OPENCL_ENV_${name} "OCL_ICD_VENDORS=${folder}" PARENT_SCOPE)
  set(RAYCASTER_OPENCL_SWITCH_${name} "${switch}" PARENT_SCOPE)
endfunction()

find_library(RAYCASTER_POCL_LIBRARY NAMES libpocl.so.2)
if(RAYCASTER_POCL_LIBRARY)
  raycaster_opencl_implementation(pocl ${RAYCASTER_POCL_LIBRARY} RUSTICL_ENABLE=unset:
                                  RAYCASTER_POCL_LIBRARY)
endif()
find_library(RAYCASTER_RUSTICL_LIBRARY NAMES libRusticlOpenCL.so.1)
if(RAYCASTER_RUSTICL_LIBRARY)
  raycaster_opencl_implementation(rusticl ${RAYCASTER_RUSTICL_LIBRARY} RUSTICL_ENABLE=set:llvmpipe
                                  RAYCASTER_RUSTICL_LIBRARY)
endif()
find_library(RAYCASTER_INTEL_OPENCL_LIBRARY NAMES libintelocl.so
             PATHS ${CMAKE_SOURCE_DIR}/.venv/lib NO_DEFAULT_PATH)
# Workaround (Intel CPU runtime, opencl-rt 2021.2): not in an AddressSanitizer build. With
# ASan's runtime loaded, it crashes (SEGV in FrontEndCompiler::ProcessResults) compiling
# any kernel, a one-line one included, on the Intel Xeon with AVX-512 (on the AMD EPYC it
# compiles). Its tests run in the main build.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  file(REMOVE_RECURSE ${RAYCASTER_VENDOR_FOLDERS}/intel)
elseif(RAYCASTER_INTEL_OPENCL_LIBRARY)
  raycaster_opencl_implementation(intel ${RAYCASTER_INTEL_OPENCL_LIBRARY} RUSTICL_ENABLE=unset:
                                  RAYCASTER_INTEL_OPENCL_LIBRARY)
endif()
message(STATUS "OpenCL implementations for the kernel tests: ${RAYCASTER_OPENCL_IMPLEMENTATIONS}")
