# bad-input case control_points_too_few (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_too_few
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/too_few.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
