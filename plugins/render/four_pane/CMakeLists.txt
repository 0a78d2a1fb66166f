# render.four_pane: the paper's Fig. 9, one instant in the three fixed planes and a free
# view, drawn with VTK's Context2D API (PNG painted on the CPU, vector SVG through gl2ps).
# Shares time bounds, link lines, ticks, painting and output with render.stick through
# kinelab_render_draw (plugins/render/common). VTK_COMPONENTS: as render.stick.
kinelab_add_plugin(render_four_pane
  SOURCES four_pane_plugin.cpp four_pane_settings.cpp four_pane_layout.cpp four_pane_figure.cpp
          four_pane_canvas.cpp
  LIBRARIES kinelab_render_draw kinelab::render kinelab::toolkit
  VTK_COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType
                 RenderingContext2D RenderingContextOpenGL2 RenderingGL2PSOpenGL2 IOExportGL2PS IOImage)
