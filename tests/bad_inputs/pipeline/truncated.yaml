kinelab: 1
name: p
stages:
  - {id: points, use: input.poi