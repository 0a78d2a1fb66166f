kinelab: 1
name: p
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
