# bad-input case dltdv_missing_column (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_missing_column
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/missing_column.csv, fps: 60}}
