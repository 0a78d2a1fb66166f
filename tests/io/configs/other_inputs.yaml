# The DLTdv and DeepLabCut readers in a pipeline (their Points2D feed sync.spline).
kinelab: 1
name: io_other_inputs
stages:
  - id: dltdv
    use: input.dltdv
    with: {file: ../data/dltdv_xypts.csv, fps: 60, landmarks: [knee, ankle], cameras: [left, right]}
  - id: dlc
    use: input.deeplabcut
    with: {file: ../data/deeplabcut_single.csv, camera: front, fps: 120, min_likelihood: 0.5}
  - id: sync
    use: sync.spline
    inputs: [dltdv, dlc]
    with: {sync_frames: {left: 1, right: 1, front: 0}}
