# bad-input case points2d_semicolons (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_semicolons
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/semicolons.csv, camera: left, fps: 100}}
