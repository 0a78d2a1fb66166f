# bad-input case control_points_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_truncated
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/truncated.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
