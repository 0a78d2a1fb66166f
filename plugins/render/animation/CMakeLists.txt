# render.animation: every frame of one view as a stick picture (time stamp, frame number),
# painted with VTK's Context2D API on the CPU (kinelab_render_draw's RasterDevice2D) in one
# canvas kept across frames, written as a PNG sequence and/or an MP4 by ffmpeg (posix_spawn,
# raw RGB frames on its stdin).
# VTK_COMPONENTS: found, linked, vtk_module_autoinit and -z nodelete (sdk/cmake/kinelabPlugin.cmake says why).
kinelab_add_plugin(render_animation
  SOURCES animation_plugin.cpp animation_settings.cpp animation_figure.cpp ffmpeg_pipe.cpp
  LIBRARIES kinelab_render_draw kinelab::render kinelab::toolkit
  VTK_COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType
                 RenderingContext2D RenderingContextOpenGL2 RenderingGL2PSOpenGL2 IOExportGL2PS IOImage)
