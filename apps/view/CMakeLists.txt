# The viewer: kinelab_view_core (the logic, no window: the playback clock, the free view's
# φ/θ from a drag, picking the link under the mouse, a rubber band's zoom, the angle of two
# links; what a pane shows as the render plugins' stick picture; tested in tests/view) and the Qt 5 Widgets application kinelab-view (app/).
file(GLOB KINELAB_VIEW_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(kinelab_view_core STATIC ${KINELAB_VIEW_CORE_SOURCES})
target_include_directories(kinelab_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
# kinelab_render_draw: the stick picture's types and the body sides (plugins/render/common).
target_link_libraries(kinelab_view_core PUBLIC kinelab::toolkit kinelab::render kinelab_render_draw PRIVATE kinelab_warnings)

add_subdirectory(app)
