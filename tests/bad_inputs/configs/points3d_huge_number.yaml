# bad-input case points3d_huge_number (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points3d_huge_number
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/huge_number.csv}}
  - {id: export, use: export.csv, inputs: [points], with: {residuals: false}}
