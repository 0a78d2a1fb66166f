# Viewer benchmark (issue 13): frames per second of the viewer's pane as shipped (VTK's Qt
# widget showing render.stick's Context2D item painted by the pipeline's CPU device) drawing
# 50 synthetic landmarks, beside the peers measured in the same process: the same item on
# VTK's OpenGL Context2D device in the same widget, the former QPainter pane, VTK polydata.
# Not part of ctest; run: ninja -C <build> bench_view   (needs an X server: xvfb-run).
find_package(Qt5 REQUIRED COMPONENTS Widgets Test)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
  RenderingContext2D RenderingContextOpenGL2 GUISupportQt IOImage)
add_executable(bench_view_kinelab view_bench.cpp)
target_link_libraries(bench_view_kinelab PRIVATE kinelab_view_app benchmark::benchmark Qt5::Test ${VTK_LIBRARIES}
  kinelab_warnings)
vtk_module_autoinit(TARGETS bench_view_kinelab MODULES ${VTK_LIBRARIES})
add_custom_target(bench_view
  COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:bench_view_kinelab>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL
  COMMENT "Viewer benchmark: the viewer's VTK surface and its peers, 50 landmarks, frames per second")
add_dependencies(bench_view bench_view_kinelab)
