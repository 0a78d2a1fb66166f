# bad-input case dltdv_duplicate_column (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_duplicate_column
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/duplicate_column.csv, fps: 60}}
