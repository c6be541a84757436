# GUI tests: QtTest against easytoy_app_lib, run under Xvfb (./test) with Mesa's software OpenGL.
# One executable per file: tests/gui/<name>_test.cpp -> test_gui_<name>, ctest gui.<name>. Each
# gets its own recovery folder, so autosave never writes into the user's.
find_package(Qt6 REQUIRED COMPONENTS Test)
easytoy_timeout(gui_timeout 120)
easytoy_timeout(recovery_timeout 180)
# Under the sanitizers Mesa's driver is preloaded, so it is not unloaded before LeakSanitizer
# names the frames of what it keeps for the process (tests/sanitize/lsan.supp).
set(gui_sanitizer_env)
if(EASYTOY_SANITIZE)
  find_file(EASYTOY_MESA_DRI swrast_dri.so PATHS /usr/lib/x86_64-linux-gnu/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(EASYTOY_MESA_DRI)
    set(gui_sanitizer_env "LD_PRELOAD=${EASYTOY_MESA_DRI}"
        "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:verify_asan_link_order=0")
  endif()
endif()
file(GLOB EASYTOY_GUI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${EASYTOY_GUI_TESTS})
  get_filename_component(file ${src} NAME_WE)
  string(REGEX REPLACE "_test$" "" name ${file})
  add_executable(test_gui_${name} ${src})
  set_target_properties(test_gui_${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(test_gui_${name} PRIVATE easytoy_app_lib easytoy_warnings Qt6::Test)
  add_test(NAME gui.${name} COMMAND test_gui_${name})
  set_tests_properties(gui.${name} PROPERTIES LABELS gui TIMEOUT ${gui_timeout}
    ENVIRONMENT "EASYTOY_RECOVERY_DIR=${CMAKE_CURRENT_BINARY_DIR}/recovery-${name}")
  if(gui_sanitizer_env)
    set_property(TEST gui.${name} APPEND PROPERTY ENVIRONMENT ${gui_sanitizer_env})
  endif()
endforeach()

# The monkey test (issue 22, item 3) replays examples/teddy.json and names the functions of the
# stacks it prints on a hang or a crash (ENABLE_EXPORTS: -rdynamic). Its own limit: the teddy is
# made first (~17 s), and what runs on the workers is waited for at the end. ./test --bench plays
# it for 10 minutes outside ctest.
if(TARGET test_gui_monkey)
  target_compile_definitions(test_gui_monkey PRIVATE EASYTOY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(test_gui_monkey PROPERTIES ENABLE_EXPORTS ON)
  easytoy_timeout(monkey_timeout 300)
  set_tests_properties(gui.monkey PROPERTIES TIMEOUT ${monkey_timeout})
endif()

# Kill -9 in the middle of work, restart, recover (drives the real executable with xdotool).
add_test(NAME gui.recovery COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recovery.sh
  $<TARGET_FILE:easytoy> $<TARGET_FILE:easytoy-cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(gui.recovery PROPERTIES LABELS gui TIMEOUT ${recovery_timeout} SKIP_RETURN_CODE 77)
