# bad-input case calibration_yaml_tab_indent (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_tab_indent
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/tab_indent.yaml}}
