# bad-input case points2d_bom_crlf (tests/bad_inputs/cases.tsv)
kinelab: 1
name: bad_points2d_bom_crlf
stages:
  - {id: left, use: input.points2d, with: {file: ../points2d/bom_crlf.csv, camera: left, fps: 100}}
