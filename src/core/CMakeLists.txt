# easytoy_core: the modelling library. No Qt, no OpenGL.
# Sources are collected per module folder, so a new algorithm file pair needs no CMake edit.
file(GLOB_RECURSE EASYTOY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(easytoy_core STATIC ${EASYTOY_CORE_SOURCES})
target_include_directories(easytoy_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(easytoy_core
  PUBLIC CGAL::CGAL Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE easytoy_warnings PkgConfig::LIBZIP Threads::Threads TinyGLTF::TinyGLTF)
target_compile_definitions(easytoy_core PUBLIC CGAL_EIGEN3_ENABLED EASYTOY_VERSION="${PROJECT_VERSION}")
# The Surface_mesh headers are the slow part of almost every core file: compile them once.
# Written as <core/mesh/mesh.h> so the generated header holds no absolute path and ccache hits
# across clones and worktrees.
target_precompile_headers(easytoy_core PRIVATE "<core/mesh/mesh.h>")
# stb_image (reference images), from Debian's libstb-dev.
target_link_libraries(easytoy_core PRIVATE PkgConfig::STB)
# Pattern pieces: Clipper (libpolyclipping-dev) offsets the seam allowance; cairo writes PDF/PNG.
target_link_libraries(easytoy_core PRIVATE PkgConfig::POLYCLIPPING PkgConfig::CAIRO)
# The preview's Newton steps may use SuiteSparse CHOLMOD (libsuitesparse-dev): pattern/simulate.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(easytoy_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(easytoy_core PRIVATE ${CHOLMOD_LIBRARY})
# The PDF nests the pattern pieces on pages with libnest2d (libnest2d-dev: header-only, on
# Clipper and NLopt). Its headers do not compile as C++20, so its one door, nest_backend.cpp, is
# built as C++17 and without the (C++20) precompiled header.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/pattern/nest_backend.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS "-std=c++17")
find_library(NLOPT_CXX_LIBRARY nlopt_cxx REQUIRED)
target_link_libraries(easytoy_core PRIVATE ${NLOPT_CXX_LIBRARY})
# util/angle.cpp: its corner-angle loop vectorises only where GCC may compute both sides of each
# select, i.e. without CGAL's -frounding-math and with no floating-point traps. It calls no CGAL
# and never runs inside CGAL's interval arithmetic (the only code that changes the rounding mode).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/util/angle.cpp PROPERTIES
  SKIP_PRECOMPILE_HEADERS ON COMPILE_OPTIONS "-fno-trapping-math;-fno-rounding-math")
