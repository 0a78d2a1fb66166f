# kinelab_render_draw: what the stock render.* plugins share beyond the toolkit-free geometry
# of kinelab::render: `from`/`to`/`at` time bounds (times or events), body sides and their
# colours, the links of one frame, axis ticks, the shared view parameters, the fitted zoom, the
# stick-picture canvas (one window kept across an animation's frames), Context2D painting
# helpers, the event lists merged and marked (dots, stacked labels), the CPU Context2D device
# (exact-coverage rasteriser, FreeType text) for PNG/RGB, PNG/SVG output and the X server check. Static and position-independent: linked into each plugin module.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
  RenderingFreeType RenderingContext2D RenderingContextOpenGL2 RenderingGL2PSOpenGL2
  IOExportGL2PS IOImage)
find_package(X11 REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
add_library(kinelab_render_draw STATIC
  time_bound.cpp frame_sampling.cpp picture_params.cpp view_settings.cpp body_lines.cpp highlight_links.cpp axis_ticks.cpp zoom_fit.cpp canvas_layout.cpp
  context_paint.cpp context_output.cpp stick_canvas.cpp x_display.cpp
  coverage_raster.cpp stroke_geometry.cpp text_bitmaps.cpp raster_device_2d.cpp raster_painter.cpp vector_twins.cpp
  event_marks.cpp label_stacking.cpp event_paint.cpp)
set_target_properties(kinelab_render_draw PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(kinelab_render_draw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_render_draw PUBLIC kinelab::render kinelab::sdk kinelab::toolkit ${VTK_LIBRARIES} X11::X11 PNG::PNG ZLIB::ZLIB)
if(TARGET kinelab_warnings)
  target_link_libraries(kinelab_render_draw PRIVATE kinelab_warnings)
endif()
# The object factories (OpenGL2 windows, the gl2ps exporter's override) register in the
# translation units that create those objects: here.
vtk_module_autoinit(TARGETS kinelab_render_draw MODULES ${VTK_LIBRARIES})
