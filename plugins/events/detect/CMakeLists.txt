kinelab_add_plugin(events_detect
  SOURCES detect_plugin.cpp contact_events.cpp
  LIBRARIES kinelab::toolkit)
