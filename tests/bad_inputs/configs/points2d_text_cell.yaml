# bad-input case points2d_text_cell (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_text_cell
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/text_cell.csv, camera: left, fps: 100}}
