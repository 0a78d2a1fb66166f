# bad-input case dltdv_bad_column (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_bad_column
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/bad_column.csv, fps: 60}}
