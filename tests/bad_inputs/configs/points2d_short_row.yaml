# bad-input case points2d_short_row (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_short_row
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/short_row.csv, camera: left, fps: 100}}
