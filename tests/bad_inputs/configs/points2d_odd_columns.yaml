# bad-input case points2d_odd_columns (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_odd_columns
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/odd_columns.csv, camera: left, fps: 100}}
