# bad-input case calibration_yaml_text_coefficient (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_text_coefficient
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/text_coefficient.yaml}}
