# bad-input case points3d_no_time_no_fps (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_no_time_no_fps
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/no_time_no_fps.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
