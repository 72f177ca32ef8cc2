# The viewer's tests, for include() from tests/CMakeLists.txt after find_package(GTest) and
# include(GoogleTest). Only when the real viewer is built (RAYCASTER_BUILD_VIEWER).
if(RAYCASTER_BUILD_VIEWER)
  # Pure parts: drag mapping, aspect-ratio camera, camera moves, title. No window, no OpenCL device.
  add_executable(viewer_unit_test
    ${CMAKE_CURRENT_LIST_DIR}/drag_mapping_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/aspect_camera_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/camera_control_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/move_preview_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/window_title_test.cpp)
  target_link_libraries(viewer_unit_test PRIVATE raycaster_viewer GTest::gtest_main)
  gtest_discover_tests(viewer_unit_test)

  # The real window under Xvfb; exits 77 (skipped) when Xvfb, xdotool or python3 is missing.
  add_test(NAME viewer_xvfb
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_xvfb_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_xvfb PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

  # A long drag in a 3840x2160 window: the saved frame equals a full render.
  add_test(NAME viewer_drag_4k
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_drag_4k_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_drag_4k PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)

  # The same at 1920x1080 on a scene of shadows and mirrors, whose drags render whole frames.
  add_test(NAME viewer_drag_mirrors
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_drag_4k_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_drag_mirrors PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77
                       ENVIRONMENT "DRAG_WIDTH=1920;DRAG_HEIGHT=1080;DRAG_FLAGS=--scene ${CMAKE_SOURCE_DIR}/tests/traced_scenes/as4_mirrors.json")

  # Orbit, pan, dolly, travel and r by xdotool: the saved frames equal --headless --camera.
  add_test(NAME viewer_camera
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_camera_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_camera PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
  # The same with every moving frame a preview: the exact frame follows once the camera
  # rests, and every save is exact.
  add_test(NAME viewer_camera_previews
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_camera_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_camera_previews PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77
                       ENVIRONMENT "CAMERA_FLAGS=--move-budget 0.001")

  # A left click picks the edited sphere; its drag's saved frame equals --headless --edit.
  add_test(NAME viewer_pick
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_pick_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_pick PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

  # First use: the launch shape tuned in the background, paused by a drag, ended by closing.
  add_test(NAME viewer_tuning
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/viewer_tuning_test.sh $<TARGET_FILE:raycaster>)
  set_tests_properties(viewer_tuning PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77)
endif()
