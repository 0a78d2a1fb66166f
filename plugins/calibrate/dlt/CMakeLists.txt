kinelab_add_plugin(calibrate_dlt SOURCES dlt_plugin.cpp calibration_points_csv.cpp calibration_report.cpp
  LIBRARIES kinelab::toolkit)
