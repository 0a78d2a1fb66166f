# bad-input case model_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_model_bom_crlf
model: ../models/bom_crlf.yaml
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
