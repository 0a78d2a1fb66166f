# bad-input case points2d_empty (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_empty
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/empty.csv, camera: left, fps: 100}}
