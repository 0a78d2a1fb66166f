# kinelab-view: the Qt 5 Widgets window over kinelab_view_core. The window's code is a static
# library (kinelab_view_app) so the GUI test drives the same window. Qt's moc runs for these
# targets only (AUTOMOC set on them, not globally). The panes are VTK's Qt widget
# (kinelab_vtk_surface) showing render.stick's Context2D item painted by the pipeline's CPU
# device; saved pictures come from the render.stick and render.four_pane plugins.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
add_library(kinelab_view_app STATIC main_window.cpp stick_pane.cpp pane_item.cpp event_slider.cpp plugin_stage.cpp
  scene_loader.cpp picture_saver.cpp)
set_target_properties(kinelab_view_app PROPERTIES AUTOMOC ON)
target_include_directories(kinelab_view_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_view_app PUBLIC kinelab_view_core kinelab_vtk_surface kinelab_host Qt5::Widgets PRIVATE kinelab_warnings)
# The plugin registry uses Boost.DLL with std::filesystem paths, as the host does.
target_compile_definitions(kinelab_view_app PRIVATE BOOST_DLL_USE_STD_FS)

add_executable(kinelab_view main.cpp)
set_target_properties(kinelab_view PROPERTIES OUTPUT_NAME kinelab-view
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(kinelab_view PRIVATE kinelab_view_app kinelab_warnings)
# The viewer reads through the stock input plugins and saves through render.stick.
if(TARGET input_points3d)
  add_dependencies(kinelab_view input_points3d input_c3d render_stick render_four_pane)
endif()
install(TARGETS kinelab_view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
