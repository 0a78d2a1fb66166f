# Conditioning (filter.butterworth, derivatives) and events: SDK math against closed forms
# and scipy, events.detect's rule on synthetic trajectories, and the plugins through the CLI.
kinelab_add_test(filter_math_test
  SOURCES butterworth_design_test.cpp butterworth_filtfilt_test.cpp residual_analysis_test.cpp
          central_difference_test.cpp filter_test_data.cpp
  LIBRARIES kinelab::toolkit)

# The rule of events.detect is compiled from the plugin's own source.
kinelab_add_test(filter_events_test
  SOURCES contact_events_test.cpp ${PROJECT_SOURCE_DIR}/plugins/events/detect/contact_events.cpp
  LIBRARIES kinelab::toolkit)
target_include_directories(filter_events_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/events/detect)

# The plugins through the CLI (configs in tests/filter/configs/).
kinelab_add_test(filter_pipeline_test
  SOURCES filter_pipeline_test.cpp filter_test_data.cpp
  LIBRARIES kinelab::toolkit)

# filter.butterworth's stage, compiled from the plugin's own sources, run with a fake context.
kinelab_add_test(filter_stage_test
  SOURCES butterworth_stage_test.cpp ${PROJECT_SOURCE_DIR}/plugins/filter/butterworth/butterworth_stage.cpp
          ${PROJECT_SOURCE_DIR}/plugins/filter/butterworth/cutoff_choice.cpp
  LIBRARIES kinelab::toolkit)
target_include_directories(filter_stage_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/filter/butterworth)
