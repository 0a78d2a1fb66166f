# bad-input case dltdv_text_cell (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_dltdv_text_cell
stages:
  - {id: cams, use: input.dltdv, with: {file: ../dltdv/text_cell.csv, fps: 60}}
