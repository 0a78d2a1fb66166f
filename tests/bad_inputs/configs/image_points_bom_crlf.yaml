# bad-input case image_points_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_image_points_bom_crlf
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../../../data/hurdling/control_points.csv
      image_points: {left: ../image_points/bom_crlf.csv}
