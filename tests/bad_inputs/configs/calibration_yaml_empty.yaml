# bad-input case calibration_yaml_empty (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_empty
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/empty.yaml}}
