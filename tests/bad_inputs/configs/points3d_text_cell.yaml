# bad-input case points3d_text_cell (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_text_cell
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/text_cell.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
