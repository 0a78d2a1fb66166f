# Frames without any input: the fps param gives the time base (t = frame / fps).
kinelab: 1
name: events_manual_no_input
stages:
  - id: marks
    use: events.manual
    with:
      frames: {touchdown: 50}
      fps: 200
