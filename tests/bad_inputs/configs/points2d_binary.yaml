# bad-input case points2d_binary (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_binary
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/binary.csv, camera: left, fps: 100}}
