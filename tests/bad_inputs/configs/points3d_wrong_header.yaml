# bad-input case points3d_wrong_header (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_wrong_header
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/wrong_header.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
