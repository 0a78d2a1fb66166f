kinelab_calibration: 2
units: m
pixel_origin: top-left
cameras:
  - name: left
    parameters: 11
    dlt: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.001]
