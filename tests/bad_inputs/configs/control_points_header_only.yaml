# bad-input case control_points_header_only (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_header_only
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/header_only.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
