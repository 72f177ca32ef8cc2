find_package(benchmark REQUIRED)

# Seeded many-sphere scenes for the benchmarks, the tests and make_scene.
add_library(raycaster_scene_generators STATIC scene_generators.cpp scene_parts.cpp sphereflake.cpp
                                              scene_json.cpp raytrace_scenes.cpp)
target_link_libraries(raycaster_scene_generators PUBLIC raycaster_host
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(make_scene make_scene.cpp)
target_link_libraries(make_scene PRIVATE raycaster_scene_generators)

# A scene file rendered by the double reference (host/reference), to look at what the
# model says where the kernels do not render yet, and to set beside a kernel's image.
add_executable(reference_render reference_render.cpp)
target_link_libraries(reference_render PRIVATE raycaster_host)

# The Embree baseline, where Debian's libembree-dev (3.13) is installed. Built by
# the project's compiler with the flags the OpenMP baseline uses, so its shading loops
# vectorise; Embree's own traversal is Embree's.
find_package(embree 3 QUIET)
if(embree_FOUND)
  find_package(OpenMP REQUIRED)
  add_library(raycaster_embree_baseline STATIC embree_spheres.cpp embree_baseline.cpp
                                               embree_tracer.cpp)
  target_link_libraries(raycaster_embree_baseline PUBLIC raycaster_host embree
                        PRIVATE OpenMP::OpenMP_CXX)
  target_compile_options(raycaster_embree_baseline PRIVATE -O3 -march=native -fno-math-errno
                                                           -fno-trapping-math)
  message(STATUS "Embree ${embree_VERSION}: building the Embree baseline")
else()
  message(STATUS "Embree 3 not found: no Embree baseline (install libembree-dev)")
endif()

# The OpenMP + SIMD baseline, built with -O3 -march=native -fopenmp (plus -fno-math-errno,
# which changes no result but lets sqrt vectorise). It is compiled by clang when there is
# one, which vectorises all of its simd loops: the baseline should be as good as it can be.
# Workaround (GCC 12): it leaves some of them scalar (masked loads and stores it cannot
# vectorise; docs/experiments.md).
find_program(RAYCASTER_CLANGXX NAMES clang++-14 clang++)
find_library(RAYCASTER_LIBOMP NAMES omp PATHS /usr/lib/llvm-14/lib)
set(BASELINE_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/openmp_baseline.cpp)
set(BASELINE_FLAGS -std=c++20 -O3 -march=native -fopenmp -fno-math-errno)
if(RAYCASTER_CLANGXX AND RAYCASTER_LIBOMP)
  set(BASELINE_OBJECT ${CMAKE_CURRENT_BINARY_DIR}/openmp_baseline.o)
  add_custom_command(
    OUTPUT ${BASELINE_OBJECT}
    COMMAND ${RAYCASTER_CLANGXX} ${BASELINE_FLAGS} -I${CMAKE_SOURCE_DIR} -c ${BASELINE_SOURCE}
            -o ${BASELINE_OBJECT}
    DEPENDS ${BASELINE_SOURCE} ${CMAKE_CURRENT_SOURCE_DIR}/openmp_baseline.h
            ${CMAKE_CURRENT_SOURCE_DIR}/light_terms.h ${CMAKE_CURRENT_SOURCE_DIR}/highlight_power.h
            ${CMAKE_SOURCE_DIR}/host/image/image.h ${CMAKE_SOURCE_DIR}/host/scene/scene.h
    COMMENT "Compiling the OpenMP baseline with clang"
    VERBATIM)
  set(BASELINE_LINK ${RAYCASTER_LIBOMP})
  set(BASELINE_COMPILER "clang")
else()
  find_package(OpenMP REQUIRED)
  add_library(openmp_baseline_gcc OBJECT ${BASELINE_SOURCE})
  target_include_directories(openmp_baseline_gcc PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(openmp_baseline_gcc PRIVATE -O3 -march=native -fno-math-errno
                                                     -fno-trapping-math)
  target_link_libraries(openmp_baseline_gcc PUBLIC OpenMP::OpenMP_CXX)
  set(BASELINE_OBJECT $<TARGET_OBJECTS:openmp_baseline_gcc>)
  set(BASELINE_LINK OpenMP::OpenMP_CXX)
  set(BASELINE_COMPILER "gcc")
endif()

add_executable(render_bench render_bench.cpp image_error.cpp ${BASELINE_OBJECT})
target_link_libraries(render_bench PRIVATE raycaster_host benchmark::benchmark ${BASELINE_LINK})
target_compile_definitions(render_bench PRIVATE RAYCASTER_BASELINE_COMPILER="${BASELINE_COMPILER}")

# Shadows and mirrors against the plain AS4 frame.
add_executable(raytrace_bench raytrace_bench.cpp image_error.cpp)
target_link_libraries(raytrace_bench PRIVATE raycaster_scene_generators benchmark::benchmark)

# A scripted orbit per scene, its steps' stages.
add_executable(camera_bench camera_bench.cpp)
target_link_libraries(camera_bench PRIVATE raycaster_scene_generators benchmark::benchmark)

# One short smoke iteration in ctest: the benchmark builds, runs and finds a device.
if(RAYCASTER_BUILD_TESTS)
  add_test(NAME render_bench_smoke
           COMMAND render_bench --benchmark_filter=512x512 --benchmark_min_time=0.01)
  set_tests_properties(render_bench_smoke PROPERTIES TIMEOUT 300)
  add_test(NAME raytrace_bench_smoke
           COMMAND raytrace_bench --benchmark_filter=CPU.*512x512 --benchmark_min_time=0.01)
  set_tests_properties(raytrace_bench_smoke PROPERTIES TIMEOUT 300)
endif()

# Frame time against sphere count, ours and Embree's side by side.
add_executable(many_spheres_bench many_spheres_bench.cpp)
target_link_libraries(many_spheres_bench PRIVATE raycaster_scene_generators benchmark::benchmark)
if(TARGET raycaster_embree_baseline)
  target_link_libraries(many_spheres_bench PRIVATE raycaster_embree_baseline)
  target_compile_definitions(many_spheres_bench PRIVATE RAYCASTER_HAVE_EMBREE=1)
endif()
if(RAYCASTER_BUILD_TESTS)
  # Both sides of one small case; a filter that matches nothing or a skipped case fails.
  add_test(NAME many_spheres_bench_smoke
           COMMAND many_spheres_bench --benchmark_filter=^\(ours|embree\)/field/3/1920x1080/
                   --benchmark_min_time=0.01)
  set(SMOKE_SIDES "ours/field/3/1920x1080")
  if(TARGET raycaster_embree_baseline)
    set(SMOKE_SIDES "embree/field/3/1920x1080.*Mrays_per_s.*ours/field|ours/field/3/1920x1080.*Mrays_per_s.*embree/field")
  endif()
  set_tests_properties(many_spheres_bench_smoke PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "${SMOKE_SIDES}"
                       FAIL_REGULAR_EXPRESSION "Failed to match;ERROR OCCURRED")
endif()

add_executable(fp32_peak fp32_peak.cpp)
target_link_libraries(fp32_peak PRIVATE raycaster_host benchmark::benchmark)

# The AS4 frame on every registered implementation at every lane count, and the cost of
# --tune there (ci/bench-implementations.sh registers them all for one run).
add_executable(implementations_bench implementations_bench.cpp)
target_link_libraries(implementations_bench PRIVATE raycaster_host benchmark::benchmark)
if(RAYCASTER_BUILD_TESTS)
  add_test(NAME implementations_bench_smoke
           COMMAND implementations_bench --benchmark_filter=^frame/.*/default/512x512
                   --benchmark_min_time=0.01)
  set_tests_properties(implementations_bench_smoke PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "frame/pocl/default/512x512"
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED;Failed to match;terminate")
endif()

# Speed against error per scene and precision mode (docs/make_precision_plot.sh).
# Scene-file reading against sphere count: the loader, the fast and the checked reader.
add_executable(scene_load_bench scene_load_bench.cpp)
target_link_libraries(scene_load_bench PRIVATE raycaster_scene_generators benchmark::benchmark)

add_executable(precision_bench precision_bench.cpp image_error.cpp)
target_link_libraries(precision_bench PRIVATE raycaster_scene_generators benchmark::benchmark)
target_compile_definitions(precision_bench PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(RAYCASTER_BUILD_TESTS)
  add_test(NAME precision_bench_smoke
           COMMAND precision_bench --benchmark_filter=^precision/as4/
                   --benchmark_min_time=0.01)
  set_tests_properties(precision_bench_smoke PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "precision/as4/precise/960x540.*share_off_gt2"
                       FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
endif()

# Secondary rays at scale, ours beside the Embree tracer.
add_executable(whitted_bench whitted_bench.cpp)
target_link_libraries(whitted_bench PRIVATE raycaster_scene_generators benchmark::benchmark)
if(TARGET raycaster_embree_baseline)
  target_link_libraries(whitted_bench PRIVATE raycaster_embree_baseline)
  target_compile_definitions(whitted_bench PRIVATE RAYCASTER_HAVE_EMBREE=1)
endif()
if(RAYCASTER_BUILD_TESTS)
  add_test(NAME whitted_bench_smoke
           COMMAND whitted_bench --benchmark_filter=/as4_mirrors/1920x1080
                   --benchmark_min_time=0.01)
  set(WHITTED_SIDES "ours/as4_mirrors/1920x1080.*shadow_Mrays_per_s")
  if(TARGET raycaster_embree_baseline)
    set(WHITTED_SIDES "embree_single/as4_mirrors/1920x1080.*reflected_Mrays_per_s")
  endif()
  set_tests_properties(whitted_bench_smoke PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "${WHITTED_SIDES}"
                       FAIL_REGULAR_EXPRESSION "Failed to match;ERROR OCCURRED")
endif()
