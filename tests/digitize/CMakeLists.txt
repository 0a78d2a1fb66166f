# The digitizer's logic without a window (prediction, session, files, tracking), the frame
# sources (kinelab::media) and the GUI driven under Xvfb (digitize_gui_test, in app/).
kinelab_add_test(digitize_core_test
  SOURCES predictor_test.cpp session_test.cpp tracker_test.cpp
  LIBRARIES kinelab_digitize_core)
kinelab_add_test(digitize_media_test SOURCES media_test.cpp LIBRARIES kinelab::media)
add_dependencies(digitize_media_test kinelab_digitize)
add_dependencies(digitize_core_test input_points2d)

# Every GUI test holds RESOURCE_LOCK x_input_focus: ctest runs them all on one Xvfb, whose
# keyboard focus and active window two of them at once take from each other (the digitizer's
# and the viewer's dialog tests run together failed, or waited on a dialog until their
# timeout, in 8 repetitions of ctest -j2; one at a time they pass). Other tests still run
# beside them.
# The GUI test has its own main (the kill test runs the same program as its child). It
# needs a display: ctest runs under xvfb-run (scripts/test, .ci/run). Tests are discovered
# at test time (PRE_TEST), when the display is there.
find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(digitize_gui_test gui_test.cpp)
target_link_libraries(digitize_gui_test PRIVATE kinelab_digitize_app kinelab_test_support GTest::gtest Qt5::Test
  kinelab_warnings)
add_dependencies(digitize_gui_test kinelab input_images input_video input_points2d input_dltdv input_deeplabcut)
gtest_discover_tests(digitize_gui_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 120 LABELS gui RESOURCE_LOCK x_input_focus)

# The File menu's dialogs driven through QTest (its own main: the QApplication on its stack).
add_executable(digitize_dialog_test dialog_test.cpp)
target_link_libraries(digitize_dialog_test PRIVATE kinelab_digitize_app kinelab_test_support GTest::gtest Qt5::Test
  kinelab_warnings)
add_dependencies(digitize_dialog_test kinelab input_images input_points2d)
gtest_discover_tests(digitize_dialog_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 120 LABELS gui RESOURCE_LOCK x_input_focus)
