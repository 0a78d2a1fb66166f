# bad-input case control_points_no_z_column (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_no_z_column
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/no_z_column.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
