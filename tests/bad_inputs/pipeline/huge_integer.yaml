kinelab: 1
name: p
stages:
  - {id: points, use: input.points3d, with: {file: ../points3d/bom_crlf.csv}}
  - {id: f, use: filter.butterworth, inputs: [points], with: {order: 99999999999999999999999}}
