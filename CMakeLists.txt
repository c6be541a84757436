cmake_minimum_required(VERSION 3.25)
project(EasyToy VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EASYTOY_WERROR   "Treat warnings as errors (CI)" OFF)
option(EASYTOY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EASYTOY_BENCH    "Build the Google Benchmark targets in bench/" OFF)
option(EASYTOY_GUI      "Build the Qt window (easytoy)" ON)
option(EASYTOY_TESTS    "Build the tests" ON)
option(EASYTOY_FUZZ     "Build the libFuzzer targets only (clang-14; ./test --fuzz)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # The precompiled header needs pch_defines/time_macros sloppiness, or ccache refuses every
  # compile; base_dir makes hits work across clones and worktrees of the project.
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" CCACHE_NOHASHDIR=1 "${CCACHE_PROGRAM}")
endif()

add_library(easytoy_warnings INTERFACE)
target_compile_options(easytoy_warnings INTERFACE -Wall -Wextra -Wnon-virtual-dtor
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
if(EASYTOY_WERROR)
  target_compile_options(easytoy_warnings INTERFACE -Werror)
endif()
if(EASYTOY_FUZZ)
  # The library is instrumented for coverage and checked by ASan/UBSan; tests/fuzz links libFuzzer.
  set(EASYTOY_GUI OFF)
  set(EASYTOY_TESTS OFF)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  # The readers then let unexpected exceptions through instead of turning them into IoError,
  # so the fuzzer sees them.
  add_compile_definitions(EASYTOY_FUZZING)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EASYTOY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC's -Wmaybe-uninitialized gives false positives under ASan (its manual says so), e.g. in
  # CGAL's boost::optional and Epic_converter: the sanitizers themselves check the real thing.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Pattern pieces: seam-allowance offsets (Clipper) and PDF/PNG pattern output (cairo).
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/cli)
if(EASYTOY_GUI)
  add_subdirectory(src/app)
endif()
if(EASYTOY_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EASYTOY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(EASYTOY_BENCH)
  add_subdirectory(bench)
endif()
