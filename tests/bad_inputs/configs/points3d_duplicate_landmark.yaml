# bad-input case points3d_duplicate_landmark (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_duplicate_landmark
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/duplicate_landmark.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
