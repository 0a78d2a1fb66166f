# bad-input case points2d_header_only (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_header_only
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/header_only.csv, camera: left, fps: 100}}
