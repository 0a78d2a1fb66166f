# render.four_pane: the paper's Fig. 9, one instant in the three fixed planes and a free
# view, drawn offscreen with VTK's Context2D API (vector SVG through gl2ps) and written as PNG.
# Shares time bounds, link lines, ticks, painting and output with render.stick through
# kinelab_render_draw (plugins/render/common).
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingContext2D RenderingContextOpenGL2 RenderingGL2PSOpenGL2
  IOExportGL2PS IOImage)
kinelab_add_plugin(render_four_pane
  SOURCES four_pane_plugin.cpp four_pane_settings.cpp four_pane_layout.cpp four_pane_figure.cpp
          four_pane_canvas.cpp
  LIBRARIES kinelab_render_draw kinelab::render kinelab::toolkit ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS render_four_pane MODULES ${VTK_LIBRARIES})
# As render.stick: VTK's factories live until process exit, so the library must stay loaded.
target_link_options(render_four_pane PRIVATE -Wl,-z,nodelete)
