# bad-input case model_empty (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_model_empty
model: ../models/empty.yaml
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
