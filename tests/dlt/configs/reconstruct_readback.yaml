# Reads back what calibrate_synthetic.yaml wrote (calib/calibration.yaml and
# calib/dlt_coefs.csv, next to this config when dlt_pipeline_test runs it) and reconstructs
# the same 2D tracks with each: both must give the same 3D points. A third calibration,
# dltdv_coefs.csv, holds the same cameras in DLTdv 1-7's pixel convention (bottom-left
# origin, 1-based), converted back by input.calibration's origin: bottom-left.
kinelab: 1
name: dlt_reconstruct_readback
stages:
  - id: cal_yaml
    use: input.calibration
    with: {file: calib/calibration.yaml}
  - id: cal_csv
    use: input.calibration
    with: {file: calib/dlt_coefs.csv, cameras: [left, right, top]}
  - id: cal_dltdv
    use: input.calibration
    with:
      file: dltdv_coefs.csv
      cameras: [left, right, top]
      origin: bottom-left
      image_height: {left: 1080, right: 1080, top: 1080}
  - id: left
    use: input.points2d
    with: {file: left.csv, camera: left, fps: 100}
  - id: right
    use: input.points2d
    with: {file: right.csv, camera: right, fps: 100}
  - id: top
    use: input.points2d
    with: {file: top.csv, camera: top, fps: 100}
  - id: recon_yaml
    use: reconstruct.dlt
    inputs: [left, right, top, cal_yaml]
  - id: recon_csv
    use: reconstruct.dlt
    inputs: [left, right, top, cal_csv]
    with: {min_cameras: 2, max_residual_px: 1.0, weights: {left: 1.0, right: 1.0, top: 1.0}}
  - id: recon_dltdv
    use: reconstruct.dlt
    inputs: [left, right, top, cal_dltdv]
  - id: export_yaml
    use: export.csv
    inputs: [recon_yaml]
    with: {prefix: yaml_}
  - id: export_csv
    use: export.csv
    inputs: [recon_csv]
    with: {prefix: csv_}
  - id: export_dltdv
    use: export.csv
    inputs: [recon_dltdv]
    with: {prefix: dltdv_}
