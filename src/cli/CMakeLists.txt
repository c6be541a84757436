file(GLOB EASYTOY_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(easytoy-cli ${EASYTOY_CLI_SOURCES})
target_link_libraries(easytoy-cli PRIVATE easytoy_core easytoy_warnings)
