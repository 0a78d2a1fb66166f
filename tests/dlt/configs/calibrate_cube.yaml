# calibrate.dlt on the real cube data (../shared/data/dlt/cube: 8 corners in cm, 4 views).
# dlt_pipeline_test runs it and checks the published tolerances in the files it writes.
kinelab: 1
name: dlt_calibrate_cube
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../../../../shared/data/dlt/cube/control_points.csv
      image_points:
        view1: ../../../../shared/data/dlt/cube/view1_image_points.csv
        view2: ../../../../shared/data/dlt/cube/view2_image_points.csv
        view3: ../../../../shared/data/dlt/cube/view3_image_points.csv
        view4: ../../../../shared/data/dlt/cube/view4_image_points.csv
      units: cm
