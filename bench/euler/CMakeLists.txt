# Euler-angle benchmarks: kinelab::math::matrix_to_euler against Eigen's eulerAngles (the
# in-process peer), and metric.euler's whole per-segment computation.
# Run: build/bench/euler/bench_euler (prints the ratios at the end).
add_executable(bench_euler euler_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/metric/euler/segment_euler.cpp)
target_include_directories(bench_euler PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/metric/euler)
target_link_libraries(bench_euler PRIVATE kinelab::toolkit benchmark::benchmark kinelab_warnings)
