# bad-input case points2d_huge_frame (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_huge_frame
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/huge_frame.csv, camera: left, fps: 100}}
