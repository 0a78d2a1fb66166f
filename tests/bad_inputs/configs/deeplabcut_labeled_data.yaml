# bad-input case deeplabcut_labeled_data (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_labeled_data
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/labeled_data.csv, camera: front, fps: 120, min_likelihood: 0.5}}
