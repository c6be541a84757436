# easytoy: the Qt window. Everything but main() lives in easytoy_app_lib so the GUI tests link it.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Svg)

file(GLOB EASYTOY_APP_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.h)
list(REMOVE_ITEM EASYTOY_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

add_library(easytoy_app_lib STATIC ${EASYTOY_APP_SOURCES} icons/icons.qrc guide/guide.qrc)
set_target_properties(easytoy_app_lib PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(easytoy_app_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(easytoy_app_lib
  PUBLIC easytoy_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Svg
  PRIVATE easytoy_warnings)

add_executable(easytoy main.cpp)
set_target_properties(easytoy PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(easytoy PRIVATE easytoy_app_lib easytoy_warnings)
