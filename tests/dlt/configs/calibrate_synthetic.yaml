# calibrate.dlt on three synthetic cameras (files written by dlt_pipeline_test next to a
# copy of this config): control points in millimetres, one image-point file per camera.
kinelab: 1
name: dlt_calibrate_synthetic
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: control_points_mm.csv
      image_points: {left: left_cal.csv, right: right_cal.csv, top: top_cal.csv}
      units: mm
