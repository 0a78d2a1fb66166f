kinelab_add_test(hurdling_pipeline_test SOURCES hurdling_pipeline_test.cpp
  LIBRARIES kinelab::toolkit)
