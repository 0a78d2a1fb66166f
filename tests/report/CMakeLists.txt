# report.html: its parts compiled in (times, findings, JSON, base64, quality sections),
# the plugin through the testing kit, the page's script against the C++ projection (node),
# and the stock run's report opened in headless Chromium.
set(_report ${PROJECT_SOURCE_DIR}/plugins/report/html)
kinelab_add_test(report_parts_test
  SOURCES report_parts_test.cpp report_sections_test.cpp
          ${_report}/event_times.cpp ${_report}/series_lookup.cpp ${_report}/findings.cpp
          ${_report}/findings_sections.cpp ${_report}/number_format.cpp
          ${_report}/base64.cpp ${_report}/measures_table.cpp ${_report}/quality_sections.cpp
          ${_report}/orientation_error.cpp
          ${_report}/svg_chart.cpp ${_report}/report_builder.cpp ${_report}/stick_data.cpp
  LIBRARIES kinelab::toolkit)
target_include_directories(report_parts_test PRIVATE ${_report} ${PROJECT_BINARY_DIR}/plugins/report/html)

kinelab_add_test(report_plugin_test SOURCES report_plugin_test.cpp LIBRARIES kinelab::toolkit)
add_dependencies(report_plugin_test report_html)

# The page's projection against kinelab::render's eq. 3 (node runs stick_view.js).
find_program(KINELAB_NODE NAMES node nodejs)
kinelab_add_test(report_projection_test SOURCES report_projection_test.cpp LIBRARIES kinelab::render)
target_compile_definitions(report_projection_test PRIVATE KINELAB_NODE="${KINELAB_NODE}"
                           KINELAB_STICK_VIEW_JS="${_report}/stick_view.js")

# The stock run's report (the whole of configs/hurdling.yaml, render stages included).
find_program(KINELAB_CHROMIUM NAMES chromium chromium-browser)
kinelab_add_test(report_stock_test SOURCES report_stock_test.cpp LIBRARIES kinelab::toolkit TIMEOUT 600)
target_compile_definitions(report_stock_test PRIVATE KINELAB_CHROMIUM="${KINELAB_CHROMIUM}")
