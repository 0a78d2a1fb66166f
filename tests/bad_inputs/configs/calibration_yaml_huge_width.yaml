# bad-input case calibration_yaml_huge_width (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_huge_width
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/huge_width.yaml}}
