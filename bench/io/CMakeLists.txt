# CSV benchmark: reading two cameras' 2D files (1.8 M image points, input.points2d's reader)
# and writing 1.2 M 3D points with residuals (export.csv's writer), against numpy's
# loadtxt/savetxt on the same files (the peer, timed by csv_numpy.py), in one run.
# Run: build/bench/io/bench_io_csv (prints the ratios at the end; ~30 s).
add_executable(bench_io_csv csv_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/input/points2d/points2d_csv_reader.cpp)
target_include_directories(bench_io_csv PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/input/points2d)
target_link_libraries(bench_io_csv PRIVATE kinelab::toolkit kinelab_bench_support kinelab_warnings)
target_compile_definitions(bench_io_csv PRIVATE
  KINELAB_BENCH_PYTHON="/usr/bin/python3"
  KINELAB_BENCH_NUMPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/csv_numpy.py")

# Rate unification: sync.spline's resampling of a 75 fps camera (20 000 frames x 30
# landmarks) onto a 150 Hz base, against scipy's CubicSpline (sync_scipy.py) on the same data.
# Run: build/bench/io/bench_io_sync (prints the ratio at the end; ~10 s).
add_executable(bench_io_sync sync_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/sync/spline/rate_unification.cpp)
target_include_directories(bench_io_sync PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/sync/spline)
target_link_libraries(bench_io_sync PRIVATE kinelab::toolkit kinelab_bench_support kinelab_warnings)
target_compile_definitions(bench_io_sync PRIVATE
  KINELAB_BENCH_PYTHON="/usr/bin/python3"
  KINELAB_BENCH_SCIPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/sync_scipy.py")
