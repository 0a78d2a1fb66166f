# bad-input case calibration_yaml_nan_coefficient (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_nan_coefficient
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/nan_coefficient.yaml}}
