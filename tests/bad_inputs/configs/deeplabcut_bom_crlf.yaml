# bad-input case deeplabcut_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_deeplabcut_bom_crlf
stages:
  - {id: dlc, use: input.deeplabcut, with: {file: ../deeplabcut/bom_crlf.csv, camera: front, fps: 120, min_likelihood: 0.5}}
