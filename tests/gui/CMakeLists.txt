# GUI tests: QtTest against easytoy_app_lib, run under Xvfb (./test) with Mesa's software OpenGL.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_gui_window window_test.cpp)
set_target_properties(test_gui_window PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_window PRIVATE easytoy_app_lib easytoy_warnings Qt6::Test)
add_test(NAME gui.window COMMAND test_gui_window)
set_tests_properties(gui.window PROPERTIES LABELS gui TIMEOUT 120
  ENVIRONMENT EASYTOY_RECOVERY_DIR=${CMAKE_CURRENT_BINARY_DIR}/recovery-window)

add_executable(test_gui_sketch sketch_test.cpp)
set_target_properties(test_gui_sketch PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_sketch PRIVATE easytoy_app_lib easytoy_warnings Qt6::Test)
add_test(NAME gui.sketch COMMAND test_gui_sketch)
set_tests_properties(gui.sketch PROPERTIES LABELS gui TIMEOUT 120
  ENVIRONMENT EASYTOY_RECOVERY_DIR=${CMAKE_CURRENT_BINARY_DIR}/recovery-sketch)

# Kill -9 in the middle of work, restart, recover (drives the real executable with xdotool).
add_test(NAME gui.recovery COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recovery.sh
  $<TARGET_FILE:easytoy> $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(gui.recovery PROPERTIES LABELS gui TIMEOUT 180 SKIP_RETURN_CODE 77)
