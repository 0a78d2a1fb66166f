# kinelab-digitize: the Qt 5 Widgets window over kinelab_digitize_core. The window's code is a
# static library (kinelab_digitize_app) so the GUI test drives the same window. Qt's moc runs
# for these targets only (AUTOMOC set on them, not globally). The frame view is VTK's Qt
# widget (kinelab_vtk_surface, as the viewer's panes) with the overlay painted by the
# pipeline's CPU Context2D device.
find_package(Qt5 REQUIRED COMPONENTS Widgets)
add_library(kinelab_digitize_app STATIC main_window.cpp frame_view.cpp overlay_item.cpp plugin_reader.cpp)
set_target_properties(kinelab_digitize_app PROPERTIES AUTOMOC ON)
target_include_directories(kinelab_digitize_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kinelab_digitize_app PUBLIC kinelab_digitize_core kinelab_vtk_surface kinelab_host kinelab::render Qt5::Widgets
  PRIVATE kinelab_warnings)
# The plugin registry uses Boost.DLL with std::filesystem paths, as the host does.
target_compile_definitions(kinelab_digitize_app PRIVATE BOOST_DLL_USE_STD_FS)

add_executable(kinelab_digitize main.cpp)
set_target_properties(kinelab_digitize PROPERTIES OUTPUT_NAME kinelab-digitize
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(kinelab_digitize PRIVATE kinelab_digitize_app kinelab_warnings)
# The digitizer reads its inputs through the stock input plugins.
if(TARGET input_images)
  add_dependencies(kinelab_digitize input_images input_video input_points2d input_dltdv input_deeplabcut)
endif()
install(TARGETS kinelab_digitize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
