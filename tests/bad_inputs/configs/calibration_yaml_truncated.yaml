# bad-input case calibration_yaml_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_truncated
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/truncated.yaml}}
