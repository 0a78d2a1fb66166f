# bad-input case model_list (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_model_list
model: ../models/list.yaml
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
