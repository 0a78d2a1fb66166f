# bad-input case points3d_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_bom_crlf
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
