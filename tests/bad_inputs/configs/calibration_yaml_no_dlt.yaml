# bad-input case calibration_yaml_no_dlt (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_no_dlt
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/no_dlt.yaml}}
