# The scene-file fuzzer (libFuzzer, clang only), added by the root CMakeLists.txt when
# RAYCASTER_BUILD_FUZZER is ON. It compiles the loader's sources itself instead of
# linking raycaster_host, so it needs no OpenCL library (only its headers, which
# app/command_line.h pulls in for kMaxImageSide) and every line it runs is instrumented.
set(RAYCASTER_FUZZ_SANITIZERS "fuzzer,address,undefined" CACHE STRING
    "-fsanitize= list for the fuzzer")

add_executable(scene_file_fuzzer
  scene_file_fuzzer.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/checked_scene_reader.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/fast_scene_reader.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/scene_file.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/strict_json.cpp
  ${PROJECT_SOURCE_DIR}/host/bounded_file.cpp
  ${PROJECT_SOURCE_DIR}/host/message_text.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/scene.cpp)
target_include_directories(scene_file_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scene_file_fuzzer PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson)
# -fno-sanitize-recover: a UBSan finding must stop the run like an ASan one, or libFuzzer
# would only print it and carry on.
set(fuzz_flags -fsanitize=${RAYCASTER_FUZZ_SANITIZERS} -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer -g)
target_compile_options(scene_file_fuzzer PRIVATE ${fuzz_flags})
target_link_options(scene_file_fuzzer PRIVATE ${fuzz_flags})
