# kinelab_vtk_surface: the drawing surface both desktop tools share: VTK's Qt widget
# (QVTKOpenGLNativeWidget) showing a picture the render library's CPU Context2D device
# (RasterDevice2D, plugins/render/common) painted, one texture upload and one framebuffer
# copy a frame (docs/viewing.md, "The drawing surface", says why this design, with figures).
find_package(Qt5 REQUIRED COMPONENTS Widgets)
find_package(VTK REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore
  InteractionStyle CommonCore)
add_library(kinelab_vtk_surface STATIC image_surface.cpp surface_check.cpp)
set_target_properties(kinelab_vtk_surface PROPERTIES AUTOMOC ON)
target_include_directories(kinelab_vtk_surface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_vtk_surface PUBLIC kinelab_render_draw Qt5::Widgets ${VTK_LIBRARIES}
  PRIVATE kinelab_warnings)
# The OpenGL2 render window factories register where they are created: here.
vtk_module_autoinit(TARGETS kinelab_vtk_surface MODULES ${VTK_LIBRARIES})
