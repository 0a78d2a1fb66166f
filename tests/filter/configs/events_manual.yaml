# Events given in the config, as times and as frames on the input's time base.
kinelab: 1
name: events_manual
stages:
  - id: in
    use: input.points3d
    with: {file: placeholder.csv}
  - id: marks
    use: events.manual
    inputs: [in]
    with:
      events: {hurdle_clearance: 0.5}
      frames: {touchdown: 30, takeoff: 12}
