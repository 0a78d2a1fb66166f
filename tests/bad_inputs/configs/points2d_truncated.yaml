# bad-input case points2d_truncated (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_truncated
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/truncated.csv, camera: left, fps: 100}}
