# Filtering benchmark: kinelab's zero-lag Butterworth (filtfilt) and Winter's residual
# analysis against scipy.signal.filtfilt (the peer, timed by filtfilt_scipy.py on the same data).
# Run: build/bench/filter/bench_filter (prints the ratios at the end; ~30 s).
add_executable(bench_filter filter_bench.cpp)
target_link_libraries(bench_filter PRIVATE kinelab::toolkit kinelab_bench_support kinelab_warnings)
target_compile_definitions(bench_filter PRIVATE
  KINELAB_BENCH_PYTHON="/usr/bin/python3"
  KINELAB_BENCH_SCIPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/filtfilt_scipy.py")
