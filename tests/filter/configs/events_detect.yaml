# A synthetic right toe trajectory (written by the test), filtered, then takeoff and
# touchdown detected; checks the stock hurdler model loads and names right_toe.
kinelab: 1
name: events_detect
model: ../../../configs/models/hurdler.yaml
stages:
  - id: in
    use: input.points3d
    with: {file: placeholder.csv}
  - id: smooth
    use: filter.butterworth
    inputs: [in]
    with: {cutoff_hz: 20}
  - id: contacts
    use: events.detect
    inputs: [smooth]
    with: {landmark: right_toe, height_threshold_m: 0.05, velocity_threshold_mps: 0.5, axis: Y}
