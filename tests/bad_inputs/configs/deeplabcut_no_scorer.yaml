# bad-input case deeplabcut_no_scorer (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_no_scorer
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/no_scorer.csv, camera: front, fps: 120, min_likelihood: 0.5}}
