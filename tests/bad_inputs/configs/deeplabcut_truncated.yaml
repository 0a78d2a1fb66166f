# bad-input case deeplabcut_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_truncated
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/truncated.csv, camera: front, fps: 120, min_likelihood: 0.5}}
