kinelab_add_plugin(metric_euler SOURCES euler_plugin.cpp segment_euler.cpp
  LIBRARIES kinelab::toolkit)
