# bad-input case dltdv_huge_camera (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_huge_camera
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/huge_camera.csv, fps: 60}}
