# bad-input case model_latin1 (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_model_latin1
model: ../models/latin1.yaml
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
