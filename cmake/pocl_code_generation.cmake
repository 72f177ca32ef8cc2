# Code generation that PoCL's kernel tests also run on this CPU, besides the native one,
# so that each kernel code path is tested on any x86-64 machine (host/opencl/kernel_path.h):
#   with AVX-512: "portable"  the portable code (RAYCASTER_AVX512=0) instead of avx512.cl's
#                 "avx2"      PoCL compiling for AVX2 (POCL_KERNELLIB_NAME=avx2, Haswell)
#   without:      "sse2"      PoCL compiling for x86-64's SSE2 baseline: 4 lanes a
#                             register, no FMA, no blend (POCL_KERNELLIB_NAME=sse2)
# The AVX-512 path itself cannot run without AVX-512, and this says so once.
# Sets RAYCASTER_POCL_CODE_GENERATIONS (names) and RAYCASTER_POCL_CODE_GENERATION_<name>
# (one ENVIRONMENT_MODIFICATION).
set(RAYCASTER_POCL_CODE_GENERATIONS "")
set(cpu_flags "")
if(EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo cpu_flags REGEX "^flags" LIMIT_COUNT 1)
endif()
if(cpu_flags MATCHES " avx512f( |$)")
  set(RAYCASTER_POCL_CODE_GENERATIONS portable avx2)
  set(RAYCASTER_POCL_CODE_GENERATION_portable "RAYCASTER_AVX512=set:0")
  set(RAYCASTER_POCL_CODE_GENERATION_avx2 "POCL_KERNELLIB_NAME=set:avx2")
elseif(cpu_flags MATCHES " sse2( |$)")
  set(RAYCASTER_POCL_CODE_GENERATIONS sse2)
  set(RAYCASTER_POCL_CODE_GENERATION_sse2 "POCL_KERNELLIB_NAME=set:sse2")
  message(STATUS "This CPU has no AVX-512: the kernels' AVX-512 path cannot run or be "
                 "tested here; PoCL's kernel tests run the portable code, natively and for SSE2")
endif()
message(STATUS "PoCL code generation for the kernel tests besides the native one: "
               "${RAYCASTER_POCL_CODE_GENERATIONS}")
