# bad-input case points2d_wrong_header (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_wrong_header
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/wrong_header.csv, camera: left, fps: 100}}
