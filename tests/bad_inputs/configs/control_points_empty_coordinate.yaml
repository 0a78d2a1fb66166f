# bad-input case control_points_empty_coordinate (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_empty_coordinate
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/empty_coordinate.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
