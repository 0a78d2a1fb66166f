# The viewer's logic without a window (tests/view/core_test.cpp) and the window driven under
# Xvfb with QTest (gui_test.cpp, its own main: QApplication before the tests).
kinelab_add_test(view_core_test SOURCES core_test.cpp LIBRARIES kinelab_view_core)

# Every GUI test holds RESOURCE_LOCK x_input_focus: ctest runs them all on one Xvfb, whose
# keyboard focus and active window two of them at once take from each other (the digitizer's
# and the viewer's dialog tests run together failed, or waited on a dialog until their
# timeout, in 8 repetitions of ctest -j2; one at a time they pass). Other tests still run
# beside them.
# The GUI test needs a display: ctest runs under xvfb-run (scripts/test, .ci/run). Tests are
# discovered at test time (PRE_TEST), when the display is there.
find_package(Qt5 REQUIRED COMPONENTS Test)
# canvas_layout.cpp: where render.stick puts its pane in the image (as tests/render compile it).
add_executable(view_gui_test gui_test.cpp ${PROJECT_SOURCE_DIR}/plugins/render/common/canvas_layout.cpp)
target_include_directories(view_gui_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/render/common)
target_link_libraries(view_gui_test PRIVATE kinelab_view_app kinelab_test_support GTest::gtest Qt5::Test
  kinelab_warnings)
add_dependencies(view_gui_test kinelab kinelab_view input_points3d input_c3d render_stick)
gtest_discover_tests(view_gui_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 300 LABELS gui RESOURCE_LOCK x_input_focus)

# The saved pictures against render.four_pane run by the test (four_pane_layout.cpp and
# canvas_layout.cpp: where the panes sit in the renderers' images), and the file dialogs
# driven through QTest.
add_executable(view_save_test save_test.cpp dialog_test.cpp ${PROJECT_SOURCE_DIR}/plugins/render/four_pane/four_pane_layout.cpp
  ${PROJECT_SOURCE_DIR}/plugins/render/common/canvas_layout.cpp)
target_include_directories(view_save_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/render/four_pane
  ${PROJECT_SOURCE_DIR}/plugins/render/common)
target_link_libraries(view_save_test PRIVATE kinelab_view_app kinelab_test_support GTest::gtest Qt5::Test
  kinelab_warnings)
add_dependencies(view_save_test kinelab kinelab_view input_points3d input_c3d render_stick render_four_pane)
gtest_discover_tests(view_save_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
  PROPERTIES TIMEOUT 300 LABELS gui RESOURCE_LOCK x_input_focus)
