# The render core (kinelab::render, sdk/render): projection (paper eqs 1-3), named views,
# Cohen-Sutherland clipping, zoom, pane mapping and landmark following. No display needed.
kinelab_add_test(render_core_test SOURCES
  axonometric_test.cpp
  axonometric_eigen_test.cpp
  clipping_test.cpp
  clipping_property_test.cpp
  viewport_test.cpp
  follow_test.cpp
  LIBRARIES kinelab::render)
