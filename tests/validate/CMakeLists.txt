# `kinelab validate` sees what stages will produce (issue 8, part 8): camera names from the
# inputs and the calibration, landmark names from a body model or a file's header, checked
# by each stock plugin's Stage::describe() before anything runs.
kinelab_add_test(validate_descriptions_test SOURCES validate_descriptions_test.cpp)
add_dependencies(validate_descriptions_test input_points2d input_points3d calibrate_dlt sync_spline reconstruct_dlt
                 filter_butterworth metric_relative_angle metric_euler metric_projected_angle metric_plane_angle
                 metric_joint_angles events_detect)
