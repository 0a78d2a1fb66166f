# bad-input case image_points_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_image_points_truncated
stages:
  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../../../data/hurdling/control_points.csv
      image_points: {left: ../image_points/truncated.csv}
