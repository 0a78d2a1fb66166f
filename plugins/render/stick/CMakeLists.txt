# render.stick: the paper's stroboscopic stick pictures (Figs 8 and 10), drawn with VTK's
# Context2D API (PNG painted on the CPU; vector SVG through gl2ps, see
# ../shared/howto/graphics-on-this-machine.md). VTK_COMPONENTS: found,
# linked, vtk_module_autoinit and -z nodelete (sdk/cmake/kinelabPlugin.cmake says why).
kinelab_add_plugin(render_stick
  SOURCES stick_plugin.cpp stick_settings.cpp stick_figure.cpp
  LIBRARIES kinelab_render_draw kinelab::render kinelab::toolkit
  VTK_COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType
                 RenderingContext2D RenderingContextOpenGL2 RenderingGL2PSOpenGL2 IOExportGL2PS IOImage)
