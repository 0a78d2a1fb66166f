# bad-input case calibration_yaml_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_bom_crlf
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/bom_crlf.yaml}}
