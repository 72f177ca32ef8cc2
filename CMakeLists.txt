cmake_minimum_required(VERSION 3.25)
project(raycaster VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RAYCASTER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RAYCASTER_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RAYCASTER_BUILD_VIEWER "Build the GLFW viewer (otherwise --headless only)" ON)
option(RAYCASTER_BUILD_FUZZER "Build the libFuzzer scene-file fuzzer (clang only; see ci/fuzz.sh)" OFF)

find_package(OpenCL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(simdjson REQUIRED)
find_package(Threads REQUIRED)
if(RAYCASTER_BUILD_VIEWER)
  find_package(glfw3 REQUIRED)
  find_package(OpenGL REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
endif()

add_compile_options(-Wall -Wextra)
# Workaround (GCC 12): its -Wrestrict fires inside libstdc++ on `"literal" + std::string` at
# -O2/-O3 (GCC bug 105651), not on our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# ---- kernels, embedded into the library -------------------------------------------
# Each kernel file includes what it uses (cmake/embed_kernels.cmake resolves the includes);
# the program is what the two entry files need.
file(GLOB KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl
     ${CMAKE_SOURCE_DIR}/kernels/*.h)
set(KERNEL_ENTRIES frame.cl tile_frame.cl)
set(KERNEL_EMBEDDED ${CMAKE_BINARY_DIR}/generated/kernel_source.cpp)
add_custom_command(
  OUTPUT ${KERNEL_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} "-DENTRIES=${KERNEL_ENTRIES}" -DKERNEL_DIR=${CMAKE_SOURCE_DIR}/kernels
          -DOUTPUT=${KERNEL_EMBEDDED}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  DEPENDS ${KERNEL_SOURCES} ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  COMMENT "Embedding the OpenCL kernels"
  VERBATIM)

# ---- host library -----------------------------------------------------------------
add_library(raycaster_host STATIC
  host/bounded_file.cpp
  host/message_text.cpp
  host/image/image.cpp
  host/image/signal_cleanup.cpp
  host/image/temporary_file.cpp
  host/opencl/device.cpp
  host/opencl/kernel_path.cpp
  host/opencl/cache_entry.cpp
  host/opencl/cache_folder.cpp
  host/opencl/opencl_errors.cpp
  host/opencl/pocl_cache.cpp
  host/opencl/pocl_threads.cpp
  host/opencl/program.cpp
  host/opencl/program_cache.cpp
  host/reference/reference.cpp
  host/accel/bvh.cpp
  host/accel/light_lists.cpp
  host/accel/shadow_casters.cpp
  host/render/conditioning.cpp
  host/render/view_precision.cpp
  host/render/float_range.cpp
  host/render/frame_timer.cpp
  host/render/launch_tuning.cpp
  host/render/launch_cache.cpp
  host/render/highlight_floor.cpp
  host/render/launch_shape.cpp
  host/render/program_config.cpp
  host/render/eye_ray_tiles.cpp
  host/render/frame_kernels.cpp
  host/render/frame_memory.cpp
  host/render/launch_policy.cpp
  host/render/ray_counter.cpp
  host/render/renderer.cpp
  host/render/renderer_program.cpp
  host/render/scene_buffers.cpp
  host/render/tile_drag.cpp
  host/render/traced_drag.cpp
  host/render/scene_layout.cpp
  host/render/tile_subset.cpp
  host/scene/scene.cpp
  host/scene/camera_motion.cpp
  host/scene/checked_scene_reader.cpp
  host/scene/fast_scene_reader.cpp
  host/scene/scene_file.cpp
  host/scene/strict_json.cpp
  host/tiles/tile_binning.cpp
  host/tiles/tile_list_split.cpp
  host/tiles/tile_cone_tree.cpp
  host/tiles/tile_grid.cpp
  ${KERNEL_EMBEDDED})
target_include_directories(raycaster_host PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(raycaster_host PUBLIC OpenCL::OpenCL CLI11::CLI11 Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson)
# stb's implementation lives in image.cpp; its own code is not ours to warn about.
set_source_files_properties(host/image/image.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-Wno-unused-function")

# ---- the command line (app/): parsing, what to render, the headless run -----------------
add_library(raycaster_app STATIC app/background_process.cpp app/command_line.cpp
            app/headless_run.cpp app/render_setup.cpp app/continue_signals.cpp app/tuning_run.cpp)
target_link_libraries(raycaster_app PUBLIC raycaster_host)

# ---- the program --------------------------------------------------------------------
if(RAYCASTER_BUILD_VIEWER)
  add_library(raycaster_viewer STATIC viewer/viewer.cpp viewer/aspect_camera.cpp viewer/drag_mapping.cpp viewer/camera_control.cpp viewer/fitted_renderer.cpp viewer/frame_saving.cpp viewer/glfw_window.cpp viewer/texture_presenter.cpp viewer/viewer_input.cpp viewer/background_tuning.cpp viewer/window_title.cpp)
  target_link_libraries(raycaster_viewer PUBLIC raycaster_app glfw OpenGL::GL PkgConfig::EPOXY)
  set(VIEWER_LIB raycaster_viewer)
else()
  add_library(raycaster_viewer STATIC viewer/viewer_unavailable.cpp)
  target_link_libraries(raycaster_viewer PUBLIC raycaster_app)
endif()
add_executable(raycaster app/main.cpp)
target_link_libraries(raycaster PRIVATE raycaster_viewer)

# ---- tests and benchmarks -----------------------------------------------------------
if(RAYCASTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RAYCASTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RAYCASTER_BUILD_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAYCASTER_BUILD_FUZZER needs clang (libFuzzer); configure with CXX=clang++")
  endif()
  add_subdirectory(fuzz)
endif()
