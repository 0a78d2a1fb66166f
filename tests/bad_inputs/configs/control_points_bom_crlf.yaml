# bad-input case control_points_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_control_points_bom_crlf
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../control_points/bom_crlf.csv
      image_points: {left: ../../../data/hurdling/left_control.csv}
