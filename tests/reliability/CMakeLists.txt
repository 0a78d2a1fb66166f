# Reliability under faults (issue 15): runs killed with SIGKILL at random moments leave
# either the previous complete run or a run.json that does not say "ok".
kinelab_add_test(run_kill_test SOURCES run_kill_test.cpp LIBRARIES host_test_helpers TIMEOUT 600 COST 40)
