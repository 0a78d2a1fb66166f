# bad-input case points3d_bad_triplet (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_bad_triplet
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bad_triplet.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
