# bad-input case dltdv_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_truncated
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/truncated.csv, fps: 60}}
