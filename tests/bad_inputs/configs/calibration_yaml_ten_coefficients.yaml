# bad-input case calibration_yaml_ten_coefficients (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_ten_coefficients
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/ten_coefficients.yaml}}
