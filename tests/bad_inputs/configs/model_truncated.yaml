# bad-input case model_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_model_truncated
model: ../models/truncated.yaml
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
