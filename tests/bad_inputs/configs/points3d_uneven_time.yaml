# bad-input case points3d_uneven_time (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_uneven_time
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/uneven_time.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
