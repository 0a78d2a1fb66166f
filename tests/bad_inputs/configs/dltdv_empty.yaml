# bad-input case dltdv_empty (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_empty
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/empty.csv, fps: 60}}
