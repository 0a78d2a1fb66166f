# bad-input case points2d_unclosed_quote (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_unclosed_quote
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/unclosed_quote.csv, camera: left, fps: 100}}
