# bad-input case model_duplicate_landmark (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_model_duplicate_landmark
model: ../models/duplicate_landmark.yaml
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
