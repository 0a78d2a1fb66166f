# bad-input case deeplabcut_two_columns_per_part (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_two_columns_per_part
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/two_columns_per_part.csv, camera: front, fps: 120, min_likelihood: 0.5}}
