# bad-input case control_points_empty (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_empty
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/empty.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
