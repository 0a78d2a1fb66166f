# The bad-input corpus (issue 15): every case of cases.tsv through the CLI.
kinelab_add_test(bad_inputs_test SOURCES bad_inputs_test.cpp LIBRARIES kinelab_host TIMEOUT 60)
