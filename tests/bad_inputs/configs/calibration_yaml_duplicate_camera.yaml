# bad-input case calibration_yaml_duplicate_camera (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_calibration_yaml_duplicate_camera
stages:
  - {id: cal, use: input.calibration, with: {file: ../calibration_yaml/duplicate_camera.yaml}}
