# bad-input case calibration_yaml_wrong_version (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_wrong_version
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/wrong_version.yaml}}
