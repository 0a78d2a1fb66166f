# bad-input case image_points_five_points (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_image_points_five_points
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../../../data/hurdling/control_points.csv
      image_points: {left: ../image_points/five_points.csv}
