# bad-input case points2d_nan_cells (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_nan_cells
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/nan_cells.csv, camera: left, fps: 100}}
