# Google Benchmark targets, built only with -DEASYTOY_BENCH=ON.
# One executable per file: bench/<name>_bench.cpp -> <name>_bench.
find_package(benchmark REQUIRED)
file(GLOB EASYTOY_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${EASYTOY_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE easytoy_core easytoy_warnings benchmark::benchmark)
endforeach()
# Benchmarks that read ../shared/testdata (ops_bench: spot.obj) find it here.
foreach(src ${EASYTOY_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  target_compile_definitions(${name} PRIVATE EASYTOY_TESTDATA="${PROJECT_SOURCE_DIR}/../shared/testdata")
endforeach()
