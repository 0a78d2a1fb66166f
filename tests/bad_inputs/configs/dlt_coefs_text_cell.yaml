# bad-input case dlt_coefs_text_cell (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dlt_coefs_text_cell
stages:
  - {id: cal, use: input.calibration, with: {file: ../dlt_coefs/text_cell.csv}}
