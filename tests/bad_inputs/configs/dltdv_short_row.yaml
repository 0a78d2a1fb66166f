# bad-input case dltdv_short_row (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_short_row
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/short_row.csv, fps: 60}}
