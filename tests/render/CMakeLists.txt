# The render core (kinelab::render, sdk/render): projection (paper eqs 1-3), named views,
# Cohen-Sutherland clipping, zoom, pane mapping and landmark following. No display needed.
kinelab_add_test(render_core_test SOURCES
  axonometric_test.cpp
  axonometric_eigen_test.cpp
  clipping_test.cpp
  clipping_property_test.cpp
  viewport_test.cpp
  follow_test.cpp
  LIBRARIES kinelab::render)

# render.stick (plugins/render/stick) through the testing kit, and configs/hurdling_pictures.yaml
# through the CLI. They render with VTK: run under an X server (xvfb-run; scripts/test does).
find_package(VTK REQUIRED COMPONENTS IOImage CommonDataModel)
kinelab_add_test(render_stick_test SOURCES
  render_stick_test.cpp
  render_stick_pipeline_test.cpp
  stick_test_support.cpp
  ${PROJECT_SOURCE_DIR}/plugins/render/stick/canvas_layout.cpp
  LIBRARIES kinelab::render VTK::IOImage VTK::CommonDataModel)
target_include_directories(render_stick_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/render/include)
add_dependencies(render_stick_test render_stick input_points2d calibrate_dlt sync_spline reconstruct_dlt
  filter_butterworth metric_relative_angle metric_euler events_detect export_csv)
