# GUI tests: QtTest against easytoy_app_lib, run under Xvfb (./test) with Mesa's software OpenGL.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(test_gui_window window_test.cpp)
set_target_properties(test_gui_window PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_window PRIVATE easytoy_app_lib easytoy_warnings Qt6::Test)
add_test(NAME gui.window COMMAND test_gui_window)
set_tests_properties(gui.window PROPERTIES LABELS gui TIMEOUT 120)

add_executable(test_gui_sketch sketch_test.cpp)
set_target_properties(test_gui_sketch PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_sketch PRIVATE easytoy_app_lib easytoy_warnings Qt6::Test)
add_test(NAME gui.sketch COMMAND test_gui_sketch)
set_tests_properties(gui.sketch PROPERTIES LABELS gui TIMEOUT 120)

add_executable(test_gui_boolean boolean_test.cpp)
set_target_properties(test_gui_boolean PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_boolean PRIVATE easytoy_app_lib easytoy_warnings Qt6::Test)
add_test(NAME gui.boolean COMMAND test_gui_boolean)
set_tests_properties(gui.boolean PROPERTIES LABELS gui TIMEOUT 120)
