# The testing kit (kinelab/testing.hpp) itself: a fixture plugin loaded by path, the host's
# ABI refusal (the wrong_abi fixture of tests/host), parameter messages compared with the
# CLI's, atomic artifacts, progress, log and stop. And sdk/examples/segment_length, built
# from its own source as a plugin, tested through the kit as a lab would test it.
kinelab_add_plugin(testing_fixture_kit
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/kit_fixture_plugin.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
# The example uses the toolkit's series helpers (kinelab/math/): once the SDK is split into
# kinelab::sdk and kinelab::toolkit, it links the toolkit too.
set(_example_libraries "")
if(TARGET kinelab::toolkit)
  set(_example_libraries kinelab::toolkit)
endif()
kinelab_add_plugin(testing_example_segment_length
  SOURCES ${PROJECT_SOURCE_DIR}/sdk/examples/segment_length/segment_length.cpp
  LIBRARIES ${_example_libraries}
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/example)

kinelab_add_test(testing_kit_test SOURCES testing_kit_test.cpp segment_length_example_test.cpp TIMEOUT 60)
add_dependencies(testing_kit_test testing_fixture_kit testing_example_segment_length host_fixture_wrong_abi)
target_compile_definitions(testing_kit_test PRIVATE
  KIT_FIXTURE_LIBRARY="$<TARGET_FILE:testing_fixture_kit>"
  KIT_FIXTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}/fixtures"
  KIT_WRONG_ABI_LIBRARY="$<TARGET_FILE:host_fixture_wrong_abi>"
  KIT_SEGMENT_LENGTH_LIBRARY="$<TARGET_FILE:testing_example_segment_length>")
