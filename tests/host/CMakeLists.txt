# Tests of the host (issue 2): fixture plugins of every kind, broken plugins, config
# errors, run behaviour, host units, the SDK package and the architecture rules.
# Fixture plugins go to ${CMAKE_CURRENT_BINARY_DIR}/fixtures/<group>, never into the stock
# bundle folder; the tests find them through KINELAB_HOST_FIXTURES.
set(_fixtures ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(_fixture_targets "")

# host_fixture(<name> <group> <source> [DEFINES <def>...] [LIBRARIES <lib>...])
function(host_fixture name group source)
  cmake_parse_arguments(ARG "" "" "DEFINES;LIBRARIES" ${ARGN})
  kinelab_add_plugin(host_fixture_${name}
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/${source}
    OUTPUT_DIRECTORY ${_fixtures}/${group}
    LIBRARIES ${ARG_LIBRARIES})
  target_include_directories(host_fixture_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
  if(ARG_DEFINES)
    target_compile_definitions(host_fixture_${name} PRIVATE ${ARG_DEFINES})
  endif()
  set(_fixture_targets ${_fixture_targets} host_fixture_${name} PARENT_SCOPE)
endfunction()

# One working plugin of each kind, plus the failing ones (fixtures/good).
host_fixture(points3d good good/points3d_source_plugin.cpp)
host_fixture(points2d good good/points2d_source_plugin.cpp)
host_fixture(calibration good good/calibration_plugin.cpp)
host_fixture(sync good good/sync_plugin.cpp)
host_fixture(reconstruct good good/reconstruct_plugin.cpp)
host_fixture(passthrough good good/passthrough_plugin.cpp)
host_fixture(metric good good/metric_plugin.cpp)
host_fixture(events good good/events_plugin.cpp)
host_fixture(renderer good good/renderer_plugin.cpp)
host_fixture(exporter good good/exporter_plugin.cpp)
host_fixture(fail good good/failing_plugin.cpp)
host_fixture(picky good good/picky_plugin.cpp)
# Stand-ins for renderers and the digitizer: libraries that link VTK and Qt. No command
# may load them unless a config uses them (lazy_loading_test.cpp).
find_package(VTK REQUIRED COMPONENTS CommonCore)
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
host_fixture(vtk_points good good/vtk_points_plugin.cpp LIBRARIES VTK::CommonCore)
host_fixture(qt_text good good/qt_text_plugin.cpp LIBRARIES Qt5::Widgets Qt5::Core)
host_fixture(two_trials good good/two_trials_plugin.cpp)
host_fixture(pair good good/pair_source_plugin.cpp)
host_fixture(buggy good good/buggy_plugin.cpp)
host_fixture(slow good good/slow_plugin.cpp)
# A plugin that declares needs_display (fixtures/display): the virtual display tests.
host_fixture(x_client display display/x_client_plugin.cpp)

# Broken plugins, one folder each (the duplicate pair shares one).
host_fixture(wrong_abi wrong_abi broken/wrong_abi_plugin.cpp DEFINES FIXTURE_WRONG_SDK_MAJOR)
# SDK minor - 1 and minor + 1: both refused while the major is 0 (kinelab/abi.hpp).
host_fixture(older_minor older_minor broken/wrong_abi_plugin.cpp DEFINES FIXTURE_OLDER_SDK_MINOR)
host_fixture(newer_minor newer_minor broken/wrong_abi_plugin.cpp DEFINES FIXTURE_NEWER_SDK_MINOR)
host_fixture(eigen_align eigen_align broken/wrong_abi_plugin.cpp DEFINES FIXTURE_WRONG_EIGEN_ALIGN)
host_fixture(missing_factory missing_factory broken/missing_factory_plugin.cpp)
host_fixture(throwing_ctor throwing_ctor broken/throwing_ctor_plugin.cpp)
host_fixture(no_record no_record broken/no_record_plugin.cpp)
host_fixture(invalid_decl invalid_decl broken/invalid_decl_plugin.cpp)
host_fixture(wrong_struct_size wrong_struct_size broken/wrong_struct_size_plugin.cpp)
host_fixture(duplicate_first duplicate broken/duplicate_plugin.cpp DEFINES FIXTURE_COPY="first")
host_fixture(duplicate_second duplicate broken/duplicate_plugin.cpp DEFINES FIXTURE_COPY="second")

add_library(host_test_helpers STATIC host_test_helpers.cpp)
target_link_libraries(host_test_helpers PUBLIC kinelab_test_support PRIVATE kinelab_warnings)
target_compile_definitions(host_test_helpers PUBLIC KINELAB_HOST_FIXTURES="${_fixtures}")

# host_test(<name> SOURCES <src>... [LIBRARIES <lib>...]): a test that may use every fixture.
function(host_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  kinelab_add_test(${name} SOURCES ${ARG_SOURCES} LIBRARIES host_test_helpers ${ARG_LIBRARIES} TIMEOUT 60)
  add_dependencies(${name} ${_fixture_targets})
endfunction()

host_test(host_units_test SOURCES sha256_test.cpp yaml_value_test.cpp suggest_test.cpp json_writer_test.cpp
                                  param_checker_test.cpp output_folder_test.cpp hashing_file_buf_test.cpp yaml_limits_test.cpp
                                  declaration_test.cpp data_kinds_test.cpp number_text_test.cpp
                                  progress_reporter_test.cpp run_fingerprint_test.cpp
                                  registry_test.cpp abi_rule_test.cpp virtual_display_unit_test.cpp
          LIBRARIES kinelab_host)
host_test(host_plugins_test SOURCES plugin_discovery_test.cpp broken_plugin_test.cpp plugin_manifest_test.cpp plugin_security_test.cpp
                                    lazy_loading_test.cpp)
# The lazy-loading test also scans the stock bundle (built with the whole tree).
target_compile_definitions(host_plugins_test PRIVATE KINELAB_BUNDLE_DIR="${KINELAB_PLUGIN_OUTPUT_DIR}")
host_test(host_config_errors_test SOURCES config_error_check.cpp config_schema_errors_test.cpp
                                          config_stage_errors_test.cpp config_graph_errors_test.cpp
                                          config_ports_errors_test.cpp plugin_bug_test.cpp
                                          cli_usage_errors_test.cpp)
host_test(host_run_test SOURCES run_record_test.cpp run_output_test.cpp run_failure_test.cpp
                                run_dataflow_test.cpp run_interrupt_test.cpp run_progress_test.cpp
                                display_test.cpp virtual_display_test.cpp run_after_test.cpp config_error_check.cpp)
host_test(host_architecture_test SOURCES architecture_test.cpp public_headers_test.cpp header_surface.cpp)

# The SDK as a lab uses it: install it, build sdk/examples/segment_length out of tree
# against the installed package, run a pipeline with it (tests/host/sdk_package_test.sh).
# The example is built with Ninja whatever generator this tree uses.
find_program(KINELAB_NINJA NAMES ninja ninja-build REQUIRED)
add_test(NAME HostSdkPackage.InstallBuildAndRunExample
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_package_test.sh
                 ${CMAKE_COMMAND} ${KINELAB_NINJA} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:kinelab> ${_fixtures}/good ${KINELAB_PYTHON}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(HostSdkPackage.InstallBuildAndRunExample PROPERTIES TIMEOUT 240)

# Named input ports with an out-of-tree plugin built against the installed SDK
# (tests/host/out_of_tree_ports_test.sh, plugin in tests/host/out_of_tree/two_trials).
add_test(NAME HostOutOfTreePorts.EachTrialOnItsOwnPort
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_ports_test.sh
                 ${CMAKE_COMMAND} ${KINELAB_NINJA} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:kinelab> ${_fixtures}/good
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(HostOutOfTreePorts.EachTrialOnItsOwnPort PROPERTIES TIMEOUT 240)

# The host's malloc set-up (issue 9), in a process of its own.
kinelab_add_test(host_process_memory_test SOURCES process_memory_test.cpp LIBRARIES kinelab_host TIMEOUT 60)
