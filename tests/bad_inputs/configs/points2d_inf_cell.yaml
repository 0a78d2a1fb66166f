# bad-input case points2d_inf_cell (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_inf_cell
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/inf_cell.csv, camera: left, fps: 100}}
