# The stock hurdling analysis (Yamada et al. 1987): two cameras -> DLT calibration ->
# spline synchronisation onto 100 Hz -> DLT reconstruction -> zero-lag low-pass ->
# knee angle of the takeoff leg through the flight phase (paper Fig. 11) and the Euler
# angles of the takeoff thigh (paper Fig. 12), with takeoff/touchdown events.
# The sample capture (data/hurdling/README.md): the takeoff leg is the LEFT leg.
kinelab: 1
name: hurdling
description: Knee angle and thigh Euler angles of the takeoff leg over a hurdle
model: models/hurdler.yaml
stages:
  - id: left
    use: input.points2d
    with: {file: ../data/hurdling/left.csv, camera: left, fps: 100}
  - id: right
    use: input.points2d
    with: {file: ../data/hurdling/right.csv, camera: right, fps: 60}

  - id: calib
    use: calibrate.dlt
    with:
      control_points: ../data/hurdling/control_points.csv
      image_points: {left: ../data/hurdling/left_control.csv, right: ../data/hurdling/right_control.csv}
      units: m

  # The sync event is in frame 12 of the left camera and frame 7 of the right one.
  - id: sync
    use: sync.spline
    inputs: [left, right]
    with: {sync_frames: {left: 12, right: 7}, rate: 100, max_gap: 5}

  - id: recon
    use: reconstruct.dlt
    inputs: [sync, calib]

  - id: filter
    use: filter.butterworth
    inputs: [recon]
    with: {order: 4, cutoff_hz: 10}

  # Paper Fig. 11: the angle between thigh and shank at the knee (straight leg ~180 deg).
  - id: knee
    use: metric.relative_angle
    inputs: [filter]
    with: {a: [left_knee, left_hip], b: [left_knee, left_ankle], name: knee_angle}

  # Paper Fig. 12: the takeoff thigh's Euler angles (X-Y-x), frame from thigh and shank.
  - id: thigh
    use: metric.euler
    inputs: [filter]
    with: {segment: left_thigh, adjacent: left_shank, name: thigh}

  - id: contacts
    use: events.detect
    inputs: [filter]
    with: {landmark: left_toe, height_threshold_m: 0.05}

  - id: export
    use: export.csv
    inputs: [filter, knee, thigh, contacts]
