# bad-input case image_points_unknown_name (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_image_points_unknown_name
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../../../data/hurdling/control_points.csv
      image_points: {left: ../image_points/unknown_name.csv}
