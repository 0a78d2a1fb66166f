# Winter's walking markers (written to a CSV by the test, file set with --set in.file=...)
# filtered at 6 Hz by the default 4th-order zero-lag Butterworth and exported.
kinelab: 1
name: filter_winter_fixed
stages:
  - id: in
    use: input.points3d
    with: {file: placeholder.csv}
  - id: smooth
    use: filter.butterworth
    inputs: [in]
    with: {order: 4, cutoff_hz: 6}
  - id: out
    use: export.csv
    inputs: [smooth]
    with: {residuals: false}
