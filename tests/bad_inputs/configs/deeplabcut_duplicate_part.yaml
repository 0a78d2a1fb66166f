# bad-input case deeplabcut_duplicate_part (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_duplicate_part
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/duplicate_part.csv, camera: front, fps: 120, min_likelihood: 0.5}}
