# bad-input case points2d_latin1_name (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_latin1_name
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/latin1_name.csv, camera: left, fps: 100}}
