kinelab_add_plugin(filter_butterworth
  SOURCES butterworth_plugin.cpp butterworth_stage.cpp cutoff_choice.cpp
  LIBRARIES kinelab::toolkit)
