# `kinelab batch` (issue 16).
kinelab_add_test(batch_units_test SOURCES batch_units_test.cpp LIBRARIES kinelab_host TIMEOUT 60)

# 200 synthetic trials, --jobs 2, killed half-way (SIGKILL, then Ctrl-C) and rerun; the
# final summary must equal a clean run's. About 3-4 minutes on 2 shared cores.
add_test(NAME batch_resume_200_trials
         COMMAND ${KINELAB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/batch_resume_test.py $<TARGET_FILE:kinelab>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(batch_resume_200_trials PROPERTIES TIMEOUT 900 COST 20 LABELS "batch;long")

# A real Slurm (slurmctld + slurmd on localhost, started and stopped by the script): a job
# array of 4 shards, merged, equals one local run. About 1 minute; needs root, slurm-wlm, munge.
add_test(NAME batch_slurm_array
         COMMAND ${KINELAB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.py $<TARGET_FILE:kinelab>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(batch_slurm_array PROPERTIES TIMEOUT 600 COST 20 LABELS "batch;long;slurm")

# A plugin that crashes (SIGSEGV) in one trial takes down that trial only. A few seconds.
kinelab_add_plugin(batch_fixture_crash SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/crash_plugin.cpp
                   OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
add_test(NAME batch_crash_isolation
         COMMAND ${KINELAB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/crash_isolation_test.py $<TARGET_FILE:kinelab>
                 ${CMAKE_CURRENT_BINARY_DIR}/fixtures
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(batch_crash_isolation PROPERTIES TIMEOUT 120 LABELS "batch")

# Trials run in long-lived trial workers: several trials per worker, a fresh worker after a
# crash, no state carried from one trial into the next, run.json equal to `kinelab run`'s,
# a worker replaced after 100 trials. A few seconds.
add_test(NAME batch_trial_workers
         COMMAND ${KINELAB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/worker_test.py $<TARGET_FILE:kinelab>
                 ${CMAKE_CURRENT_BINARY_DIR}/fixtures
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(batch_trial_workers PROPERTIES TIMEOUT 180 LABELS "batch")
