# bad-input case points3d_inf_cell (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_inf_cell
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/inf_cell.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
