# Every test here carries the label `render` (`ctest -L render`; kinelab_add_test reads it).
set(KINELAB_TEST_LABELS render)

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

# The CPU Context2D device (plugins/render/common/raster_device_2d.hpp) against closed forms:
# ink = area for lines, rectangles, discs; clipping; alpha; text inside its bounds. No display.
kinelab_add_test(raster_device_test SOURCES raster_device_test.cpp LIBRARIES kinelab_render_draw)

# render.stick (plugins/render/stick) through the testing kit, and configs/hurdling.yaml (the
# stock run, Figs 8-12) through the CLI. The testing-kit tests render with VTK under an X server
# (xvfb-run; scripts/test does); the CLI runs start without a display (the host starts Xvfb).
find_package(VTK REQUIRED COMPONENTS IOImage CommonDataModel)
# The renderer tests' PNG reader, colour matching and synthetic walker.
add_library(render_test_support STATIC stick_test_support.cpp)
target_link_libraries(render_test_support PUBLIC kinelab::sdk VTK::IOImage VTK::CommonDataModel
  PRIVATE kinelab_warnings)
kinelab_add_test(render_stick_test SOURCES
  render_stick_test.cpp
  render_stick_pipeline_test.cpp
  ${PROJECT_SOURCE_DIR}/plugins/render/common/canvas_layout.cpp
  LIBRARIES kinelab::render render_test_support)
target_include_directories(render_stick_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/render/include)
add_dependencies(render_stick_test render_stick render_four_pane render_plot input_points2d calibrate_dlt sync_spline reconstruct_dlt
  filter_butterworth metric_relative_angle metric_euler events_detect export_csv)

# render.four_pane (plugins/render/four_pane) through the testing kit; under an X server.
kinelab_add_test(render_four_pane_test SOURCES
  render_four_pane_test.cpp
  ${PROJECT_SOURCE_DIR}/plugins/render/four_pane/four_pane_layout.cpp
  LIBRARIES kinelab::render render_test_support)
target_include_directories(render_four_pane_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/render/include)
add_dependencies(render_four_pane_test render_four_pane)

# render.plot (plugins/render/plot) through the testing kit; under an X server.
kinelab_add_test(render_plot_test SOURCES render_plot_test.cpp LIBRARIES render_test_support)
add_dependencies(render_plot_test render_plot)

# render.animation (plugins/render/animation) through the testing kit; under an X server, with
# the Debian package ffmpeg (ffmpeg and ffprobe on PATH) for the MP4 path.
kinelab_add_test(render_animation_test SOURCES
  render_animation_test.cpp
  ${PROJECT_SOURCE_DIR}/plugins/render/common/canvas_layout.cpp
  LIBRARIES kinelab::render render_test_support)
target_include_directories(render_animation_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/render/include)
add_dependencies(render_animation_test render_animation)

# Every renderer against stored reference images (tests/render/reference/*.png); under an X
# server. Regenerate with scripts/update-render-references.
kinelab_add_test(render_reference_test SOURCES render_reference_test.cpp image_compare.cpp
  LIBRARIES render_test_support)
add_dependencies(render_reference_test render_stick render_four_pane render_plot render_animation)

# Events of both feet (several event lists) on every renderer, the merge and the label
# stacking; under an X server.
kinelab_add_test(render_events_test SOURCES render_events_test.cpp
  LIBRARIES kinelab_render_draw render_test_support)
add_dependencies(render_events_test render_stick render_four_pane render_plot render_animation)
