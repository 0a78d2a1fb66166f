# bad-input case dltdv_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_bom_crlf
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/bom_crlf.csv, fps: 60}}
