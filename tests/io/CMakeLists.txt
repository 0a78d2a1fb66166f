# Inputs, synchronisation, gap filling and CSV export (issue 3's inputs/sync/exports,
# issue 4's fill.spline and series export). Plugin tests load the built plugin libraries
# in-process through the testing kit (kinelab/testing.hpp); pipeline tests run the CLI.
set(_io_plugins input_points2d input_dltdv input_deeplabcut input_points3d sync_spline fill_spline export_csv)

kinelab_add_test(io_csv_test SOURCES csv_table_test.cpp csv_writer_test.cpp fixed_point_text_test.cpp line_end_check_test.cpp points3d_csv_test.cpp
  LIBRARIES kinelab::toolkit)
kinelab_add_test(io_spline_test SOURCES cubic_spline_test.cpp
  LIBRARIES kinelab::toolkit)

add_library(kinelab_io_fixture STATIC io_fixture.cpp)
target_link_libraries(kinelab_io_fixture PUBLIC kinelab_test_support PRIVATE kinelab_warnings)
kinelab_add_test(io_plugin_test
  SOURCES input_points2d_test.cpp input_dltdv_test.cpp input_deeplabcut_test.cpp sync_spline_test.cpp
          sync_spline_reference_test.cpp fill_spline_test.cpp export_csv_test.cpp
          export_csv_numbers_test.cpp progress_and_stop_test.cpp sync_subframe_test.cpp
  LIBRARIES kinelab::toolkit kinelab_io_fixture)
add_dependencies(io_plugin_test ${_io_plugins} filter_butterworth)

kinelab_add_test(io_pipeline_test SOURCES pipeline_test.cpp
  LIBRARIES kinelab::toolkit)
add_dependencies(io_pipeline_test ${_io_plugins})

# read_csv's file reader itself (internal to the toolkit: its source is compiled in, with
# the hook that changes a file in the middle of the read).
kinelab_add_test(io_file_view_test SOURCES file_view_test.cpp ${PROJECT_SOURCE_DIR}/sdk/src/io/file_view.cpp
  LIBRARIES kinelab::toolkit)
target_include_directories(io_file_view_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src)

# The e2e pipeline's output bytes against those of the tree before issue 9 (runs the CLI
# and bench/e2e/make_capture.py with /usr/bin/python3 and numpy).
kinelab_add_test(io_e2e_output_bytes_test SOURCES e2e_output_bytes_test.cpp LIBRARIES kinelab_sha256)
add_dependencies(io_e2e_output_bytes_test input_points2d calibrate_dlt sync_spline reconstruct_dlt export_csv)
