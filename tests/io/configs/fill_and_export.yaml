# Read 3D points back, fill gaps of up to 2 frames, export points and residuals.
kinelab: 1
name: io_fill_and_export
stages:
  - id: points
    use: input.points3d
    with: {file: ../data/points3d_gappy.csv}
  - id: fill
    use: fill.spline
    inputs: [points]
    with: {max_gap: 2}
  - id: export
    use: export.csv
    inputs: [fill]
    with: {prefix: filled_}
