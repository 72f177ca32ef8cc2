find_package(GTest REQUIRED)
include(GoogleTest)

function(raycaster_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE raycaster_host GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # PoCL's first kernel build is slow; give discovery and each test room.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

raycaster_gtest(kernel_vs_reference_test kernel_vs_reference_test.cpp)
raycaster_gtest(reference_test reference_test.cpp)
raycaster_gtest(image_test image_test.cpp)
raycaster_gtest(scene_test scene_test.cpp)
raycaster_gtest(command_line_test command_line_test.cpp)
target_compile_definitions(command_line_test PRIVATE RAYCASTER_EXE="$<TARGET_FILE:raycaster>"
                                                     RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(command_line_test raycaster)
raycaster_gtest(scene_file_test scene_file_test.cpp)
target_compile_definitions(scene_file_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
raycaster_gtest(hard_cases_test hard_cases_test.cpp)
target_compile_definitions(hard_cases_test PRIVATE RAYCASTER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(RAYCASTER_BUILD_BENCH) # the generators and the Embree baseline live in bench/
  raycaster_gtest(scene_generators_test scene_generators_test.cpp)
  target_link_libraries(scene_generators_test PRIVATE raycaster_scene_generators)
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    raycaster_gtest(embree_baseline_test embree_baseline_test.cpp)
    target_link_libraries(embree_baseline_test PRIVATE raycaster_embree_baseline
                                                       raycaster_scene_generators)
  endif()
endif()
include(viewer/viewer_tests.cmake)
