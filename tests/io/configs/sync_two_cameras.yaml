# Two cameras at 100 and 60 fps, the sync event in frame 4 (left) and frame 3 (right),
# put on one 100 Hz time base by sync.spline.
kinelab: 1
name: io_sync_two_cameras
stages:
  - id: left
    use: input.points2d
    with: {file: ../data/sync_left.csv, camera: left, fps: 100}
  - id: right
    use: input.points2d
    with: {file: ../data/sync_right.csv, camera: right, fps: 60}
  - id: sync
    use: sync.spline
    inputs: [left, right]
    with: {sync_frames: {left: 4, right: 3}, max_gap: 10}
