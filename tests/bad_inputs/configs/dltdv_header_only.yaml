# bad-input case dltdv_header_only (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_header_only
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/header_only.csv, fps: 60}}
