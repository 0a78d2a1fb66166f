# bad-input case control_points_duplicate_name (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_duplicate_name
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/duplicate_name.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
