# The bad-input corpus (issue 15): every case of cases.tsv through the CLI.
kinelab_add_test(bad_inputs_test SOURCES bad_inputs_test.cpp LIBRARIES kinelab_host TIMEOUT 60)
# Its tests are listed from cases.tsv when the executable is built: a new case must rebuild it.
set_property(SOURCE bad_inputs_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.tsv)
