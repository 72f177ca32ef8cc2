find_package(benchmark REQUIRED)
find_package(OpenMP REQUIRED)

# The baseline is built the way the issue names: -O3 -march=native -fopenmp.
add_library(openmp_baseline STATIC openmp_baseline.cpp)
target_link_libraries(openmp_baseline PUBLIC raycaster_host OpenMP::OpenMP_CXX)
target_compile_options(openmp_baseline PRIVATE -O3 -march=native)

add_executable(render_bench render_bench.cpp image_error.cpp)
target_link_libraries(render_bench PRIVATE raycaster_host openmp_baseline benchmark::benchmark)

# One short smoke iteration in ctest: the benchmark builds, runs and finds a device.
if(RAYCASTER_BUILD_TESTS)
  add_test(NAME render_bench_smoke
           COMMAND render_bench --benchmark_filter=512x512 --benchmark_min_time=0.01)
  set_tests_properties(render_bench_smoke PROPERTIES TIMEOUT 300)
endif()
