# bad-input case points2d_duplicate_landmark (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_duplicate_landmark
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/duplicate_landmark.csv, camera: left, fps: 100}}
