# bad-input case deeplabcut_text_likelihood (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_text_likelihood
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/text_likelihood.csv, camera: front, fps: 120, min_likelihood: 0.5}}
