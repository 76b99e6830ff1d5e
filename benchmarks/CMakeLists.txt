# Google Benchmark of the hot kernels (Debian: `apt-get install libbenchmark-dev`).
# Enabled by -DTWOWHEEL_BUILD_BENCHMARKS=ON; run build/<dir>/benchmarks/kernels_benchmark.
find_package(benchmark REQUIRED)

add_executable(kernels_benchmark kernels_benchmark.cpp)
target_link_libraries(kernels_benchmark PRIVATE twowheel::twowheel twowheel_warnings
                      benchmark::benchmark)
