# bad-input case points3d_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_truncated
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/truncated.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
