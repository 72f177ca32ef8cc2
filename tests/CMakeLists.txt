find_package(GTest REQUIRED)
include(GoogleTest)

function(raycaster_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE raycaster_app GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # PoCL's first kernel build is slow; give discovery and each test room.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Runs `name`'s tests again on every implementation but the default one (which all the
# tests run on), as "<implementation>.<suite>.<test>". Not in a sanitizer build: what it
# checks is the kernels, which do not depend on how the host was instrumented, and the
# other runtimes' own allocations would need suppressions of their own.
include(${CMAKE_SOURCE_DIR}/cmake/opencl_implementations.cmake)
function(raycaster_on_every_implementation name)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    return()
  endif()
  foreach(implementation IN LISTS RAYCASTER_OPENCL_IMPLEMENTATIONS)
    if(NOT implementation STREQUAL "pocl")
      # rusticl's tests are the longest (its compiler): started first, so that a fresh
      # clone's ctest -j (no cost data yet) ends on short tests rather than on them
      set(cost "")
      if(implementation STREQUAL "rusticl")
        set(cost COST 10)
      endif()
      gtest_discover_tests(${name} TEST_PREFIX "${implementation}."
                           DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 300 ${cost} LABELS ${implementation}
                                      ENVIRONMENT "${RAYCASTER_OPENCL_ENV_${implementation}}"
                                      ENVIRONMENT_MODIFICATION
                                      "${RAYCASTER_OPENCL_SWITCH_${implementation}}")
    endif()
  endforeach()
endfunction()

raycaster_gtest(kernel_vs_reference_test kernel_vs_reference_test.cpp)
raycaster_gtest(reference_test reference_test.cpp)
raycaster_gtest(reference_raytrace_test reference_raytrace_test.cpp)
raycaster_gtest(tile_binning_test tile_binning_test.cpp)
raycaster_gtest(tile_cone_tree_test tile_cone_tree_test.cpp)
raycaster_gtest(tile_subset_test tile_subset_test.cpp)
raycaster_gtest(tile_kernel_test tile_kernel_test.cpp)
raycaster_gtest(kernel_path_test kernel_path_test.cpp)
raycaster_gtest(incremental_frames_test incremental_frames_test.cpp)
raycaster_gtest(frame_timer_test frame_timer_test.cpp)
target_compile_definitions(tile_kernel_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
raycaster_gtest(image_test image_test.cpp)
raycaster_gtest(scene_test scene_test.cpp)
raycaster_gtest(highlight_floor_test highlight_floor_test.cpp)
raycaster_gtest(device_messages_test device_messages_test.cpp)
raycaster_gtest(pocl_cache_test pocl_cache_test.cpp)
raycaster_gtest(program_cache_test program_cache_test.cpp)
raycaster_gtest(cache_entry_test cache_entry_test.cpp)
# PoCL's programs are left to PoCL's own cache; with it off they come to the program
# cache, whose store, load and rebuild this run checks on PoCL too (not in a sanitizer
# build, as for the other implementations' runs below).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  gtest_discover_tests(program_cache_test TEST_PREFIX "pocl_uncached." TEST_FILTER "ProgramCache.*"
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "POCL_KERNEL_CACHE=0")
endif()
raycaster_gtest(launch_tuning_test launch_tuning_test.cpp)
raycaster_gtest(background_process_test background_process_test.cpp)
raycaster_gtest(command_line_test command_line_test.cpp)
target_compile_definitions(command_line_test PRIVATE RAYCASTER_EXE="$<TARGET_FILE:raycaster>"
                                                     RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RAYCASTER_OPENCL_VENDOR_FOLDERS="${RAYCASTER_VENDOR_FOLDERS}")
add_dependencies(command_line_test raycaster)
raycaster_gtest(scene_file_test scene_file_test.cpp)
target_compile_definitions(scene_file_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
raycaster_gtest(fast_scene_reader_test fast_scene_reader_test.cpp)
target_compile_definitions(fast_scene_reader_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
raycaster_gtest(float_float_test float_float_test.cpp)
raycaster_gtest(bvh_test bvh_test.cpp)
raycaster_gtest(light_lists_test light_lists_test.cpp)
raycaster_gtest(shadow_casters_test shadow_casters_test.cpp)
raycaster_gtest(camera_motion_test camera_motion_test.cpp)
raycaster_gtest(kernel_bvh_test kernel_bvh_test.cpp)
raycaster_gtest(hard_cases_test hard_cases_test.cpp)
target_compile_definitions(hard_cases_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(RAYCASTER_BUILD_BENCH) # the generators and the Embree baseline live in bench/
  raycaster_gtest(scene_generators_test scene_generators_test.cpp)
  target_link_libraries(scene_generators_test PRIVATE raycaster_scene_generators)
  raycaster_gtest(raytrace_scenes_test raytrace_scenes_test.cpp)
  target_link_libraries(raytrace_scenes_test PRIVATE raycaster_scene_generators)
  raycaster_gtest(kernel_trace_test kernel_trace_test.cpp)
  target_link_libraries(kernel_trace_test PRIVATE raycaster_scene_generators)
  target_compile_definitions(kernel_trace_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  raycaster_gtest(kernel_light_lists_test kernel_light_lists_test.cpp)
  target_link_libraries(kernel_light_lists_test PRIVATE raycaster_scene_generators)
  raycaster_gtest(traced_drag_test traced_drag_test.cpp)
  target_link_libraries(traced_drag_test PRIVATE raycaster_scene_generators)
  raycaster_gtest(tile_kernel_scenes_test tile_kernel_scenes_test.cpp)
  target_link_libraries(tile_kernel_scenes_test PRIVATE raycaster_scene_generators)
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    raycaster_gtest(embree_baseline_test embree_baseline_test.cpp)
    target_link_libraries(embree_baseline_test PRIVATE raycaster_embree_baseline
                                                       raycaster_scene_generators)
    raycaster_gtest(embree_tracer_test embree_tracer_test.cpp)
    target_link_libraries(embree_tracer_test PRIVATE raycaster_embree_baseline
                                                     raycaster_scene_generators)
  endif()
endif()
# In a LeakSanitizer build: a leak of ours is still reported, with PoCL loaded and the
# suppressions of ci/sanitize.sh in force. The report must name the canary's own module
# or source file (symbolised or not), so a suppression that swallowed it fails the test.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[a-z,]*address")
  add_executable(sanitizer_leak_canary sanitizer_leak_canary.cpp)
  target_link_libraries(sanitizer_leak_canary PRIVATE raycaster_app)
  add_test(NAME sanitizer_leak_canary COMMAND sanitizer_leak_canary)
  set_tests_properties(sanitizer_leak_canary PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
                       "Direct leak of 48 byte\\(s\\).*sanitizer_leak_canary")
endif()
# The kernels on Oclgrind's simulated device, which checks every memory access, data race
# and use of an uninitialised value (ci/oclgrind.sh), where oclgrind is installed. Not in
# a sanitizer build: oclgrind runs the program with LD_PRELOAD, which the ASan runtime
# refuses ("ASan runtime does not come first in initial library list"), and the kernels
# do not depend on how the host was instrumented.
find_program(OCLGRIND_EXECUTABLE oclgrind)
if(OCLGRIND_EXECUTABLE AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME oclgrind COMMAND bash ${CMAKE_SOURCE_DIR}/ci/oclgrind.sh $<TARGET_FILE:raycaster>
                                 $<TARGET_FILE:incremental_frames_test>)
  # the longest single test (about two minutes in a fresh clone's run): started first
  set_tests_properties(oclgrind PROPERTIES TIMEOUT 400 COST 100
                                           ENVIRONMENT OCLGRIND=${OCLGRIND_EXECUTABLE})
endif()
# The kernel against the reference, the hard cases, the tiled kernel against the
# all-spheres one and the randomized scenes, on every implementation.
foreach(kernel_test kernel_vs_reference_test hard_cases_test tile_kernel_test kernel_path_test
                    float_float_test kernel_bvh_test
                    incremental_frames_test program_cache_test launch_tuning_test)
  raycaster_on_every_implementation(${kernel_test})
endforeach()
foreach(bench_kernel_test tile_kernel_scenes_test kernel_trace_test traced_drag_test
                          kernel_light_lists_test)
  if(TARGET ${bench_kernel_test})
    raycaster_on_every_implementation(${bench_kernel_test})
  endif()
endforeach()
# The commands of the README and the user documents, as a reader runs them
# (tests/readme_commands_test.sh).
add_test(NAME readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands_test.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE:raycaster>)
set_tests_properties(readme_commands PROPERTIES TIMEOUT 300)
# host/'s rooms include only lower rooms (ci/check_rooms.sh holds the table).
add_test(NAME rooms_include_only_lower_rooms
         COMMAND bash ${CMAKE_SOURCE_DIR}/ci/check_rooms.sh ${CMAKE_SOURCE_DIR})
# docs/performance.md's and the README's tables are what docs/make_performance.py makes of
# their JSONs.
add_test(NAME performance_tables_are_generated
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/docs/make_performance.py --check
                 ${CMAKE_SOURCE_DIR}/docs/performance.md ${CMAKE_SOURCE_DIR}/README.md)
# The documents speak of the program alone (ci/check_docs_words.sh), and every citation of a
# document's section names a heading it has (ci/check_doc_references.py).
add_test(NAME docs_speak_of_the_program
         COMMAND bash ${CMAKE_SOURCE_DIR}/ci/check_docs_words.sh ${CMAKE_SOURCE_DIR})
add_test(NAME doc_references_resolve
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/ci/check_doc_references.py
                 ${CMAKE_SOURCE_DIR})
# The AVX-512 path compiled for an AVX-512 CPU by clang, on any machine (it runs only on
# one that has it): ci/avx512_compile_check.sh.
find_program(RAYCASTER_OPENCL_CLANG NAMES clang-14 clang)
if(RAYCASTER_OPENCL_CLANG AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME avx512_path_compiles
           COMMAND bash ${CMAKE_SOURCE_DIR}/ci/avx512_compile_check.sh ${RAYCASTER_OPENCL_CLANG}
                   ${KERNEL_EMBEDDED})
  set_tests_properties(avx512_path_compiles PROPERTIES TIMEOUT 300)
  # each kernel file compiles from its own includes: ci/check_kernel_includes.sh
  add_test(NAME kernel_files_include_what_they_use
           COMMAND bash ${CMAKE_SOURCE_DIR}/ci/check_kernel_includes.sh ${CMAKE_SOURCE_DIR}
                   ${RAYCASTER_OPENCL_CLANG})
endif()
# The kernels' tests again on PoCL with other code generation for this CPU, as
# "pocl_<generation>.<suite>.<test>" (cmake/pocl_code_generation.cmake). Not the cache
# and tuning tests: what differs is the compiled kernel, not the host.
include(${CMAKE_SOURCE_DIR}/cmake/pocl_code_generation.cmake)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND RAYCASTER_OPENCL_ENV_pocl)
  foreach(generation IN LISTS RAYCASTER_POCL_CODE_GENERATIONS)
    foreach(kernel_test kernel_vs_reference_test hard_cases_test tile_kernel_test kernel_path_test
                        float_float_test kernel_bvh_test incremental_frames_test tile_kernel_scenes_test
                        kernel_trace_test traced_drag_test kernel_light_lists_test)
      if(TARGET ${kernel_test})
        gtest_discover_tests(${kernel_test} TEST_PREFIX "pocl_${generation}."
                             DISCOVERY_TIMEOUT 60
                             PROPERTIES TIMEOUT 300 LABELS pocl_${generation}
                                        ENVIRONMENT "${RAYCASTER_OPENCL_ENV_pocl}"
                                        ENVIRONMENT_MODIFICATION
                                        "${RAYCASTER_POCL_CODE_GENERATION_${generation}}")
      endif()
    endforeach()
  endforeach()
endif()
include(viewer/viewer_tests.cmake)
