# Angles, Euler angles, angular velocity (issue 4): the SDK math and the metric plugins.
kinelab_add_test(euler_math_test SOURCES
  euler_sequences_test.cpp
  euler_scipy_test.cpp
  angular_velocity_test.cpp
  vector_angles_test.cpp
  segment_frame_test.cpp
  angle_series_test.cpp
  LIBRARIES kinelab::toolkit)

# The plugin tests load the built plugin libraries (as the host does).
kinelab_add_test(euler_plugins_test SOURCES
  metric_fixture.cpp
  euler_plugin_test.cpp
  angle_plugins_test.cpp
  joint_angles_test.cpp
  LIBRARIES kinelab::toolkit)
add_dependencies(euler_plugins_test metric_euler metric_relative_angle metric_projected_angle metric_plane_angle
                 metric_joint_angles)

# Pipelines through the CLI (input.points3d and export.csv come from the input/export plugins).
kinelab_add_test(euler_pipeline_test SOURCES metric_fixture.cpp euler_pipeline_test.cpp
  LIBRARIES kinelab::toolkit)
add_dependencies(euler_pipeline_test metric_euler metric_relative_angle metric_projected_angle metric_plane_angle
                 metric_joint_angles)
foreach(_peer input_points3d export_csv)
  if(TARGET ${_peer})
    add_dependencies(euler_pipeline_test ${_peer})
  endif()
endforeach()
