# bad-input case dlt_coefs_ten_rows (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dlt_coefs_ten_rows
stages:
  - {id: cal, use: input.calibration, with: {file: ../dlt_coefs/ten_rows.csv}}
