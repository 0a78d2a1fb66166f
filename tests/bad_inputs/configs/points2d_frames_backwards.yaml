# bad-input case points2d_frames_backwards (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_frames_backwards
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/frames_backwards.csv, camera: left, fps: 100}}
