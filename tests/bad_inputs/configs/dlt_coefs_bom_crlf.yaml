# bad-input case dlt_coefs_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dlt_coefs_bom_crlf
stages:
  - {id: cal, use: input.calibration, with: {file: ../dlt_coefs/bom_crlf.csv}}
