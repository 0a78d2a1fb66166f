# report.html: report.md and a self-contained report.html of a run (figures embedded, the
# interactive stick view as plain script). No VTK: it reads the figures render.* wrote.
# The view's script is stick_view.js, embedded at configure time (tests run it in node too).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/stick_view.js KINELAB_STICK_VIEW_JS)
configure_file(stick_view_js.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/stick_view_js.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stick_view.js)
kinelab_add_plugin(report_html
  SOURCES report_plugin.cpp report_settings.cpp report_builder.cpp event_times.cpp series_lookup.cpp findings.cpp
          findings_sections.cpp quality_sections.cpp orientation_error.cpp measures_table.cpp number_format.cpp
          svg_chart.cpp stick_data.cpp base64.cpp markdown_writer.cpp html_writer.cpp
  LIBRARIES kinelab::toolkit)
target_include_directories(report_html PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
