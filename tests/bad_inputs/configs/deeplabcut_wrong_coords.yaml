# bad-input case deeplabcut_wrong_coords (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_wrong_coords
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/wrong_coords.csv, camera: front, fps: 120, min_likelihood: 0.5}}
