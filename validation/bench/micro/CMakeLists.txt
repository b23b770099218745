# Google Benchmark micro-benchmarks of the hot kernels (collider pair search,
# contact law, integrator, force reduction) and of the machine's limits
# (memory bandwidth, flop rate) for docs/performance.md's roofline. Built
# when Debian's libbenchmark-dev is installed; not part of the tests:
#   build/bin/gouge_microbench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: gouge_microbench not built")
  return()
endif()
add_executable(gouge_microbench microbench.cpp machine_limits.cpp)
target_link_libraries(gouge_microbench PRIVATE gouge_core benchmark::benchmark_main OpenMP::OpenMP_CXX)
target_include_directories(gouge_microbench PRIVATE "${CMAKE_SOURCE_DIR}/plugins/collider")
target_sources(gouge_microbench PRIVATE "${CMAKE_SOURCE_DIR}/plugins/collider/pair_search.cpp")
target_compile_definitions(gouge_microbench PRIVATE GOUGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(gouge_microbench PRIVATE ${GOUGE_WARNINGS})
