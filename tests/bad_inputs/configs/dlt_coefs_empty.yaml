# bad-input case dlt_coefs_empty (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dlt_coefs_empty
stages:
  - {id: cal, use: input.calibration, with: {file: ../dlt_coefs/empty.csv}}
