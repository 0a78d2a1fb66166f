# Winter's walking markers, cutoff chosen per landmark by Winter's residual analysis.
kinelab: 1
name: filter_winter_auto
stages:
  - id: in
    use: input.points3d
    with: {file: placeholder.csv}
  - id: smooth
    use: filter.butterworth
    inputs: [in]
    with: {cutoff: auto}
  - id: out
    use: export.csv
    inputs: [smooth]
    with: {residuals: false}
