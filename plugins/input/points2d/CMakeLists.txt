kinelab_add_plugin(input_points2d SOURCES points2d_plugin.cpp points2d_csv_reader.cpp
  LIBRARIES kinelab::toolkit)
