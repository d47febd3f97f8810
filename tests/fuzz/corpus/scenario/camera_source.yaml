camera:
  source: {kind: folder, path: "does/not/exist", loop: true}
  fps: 1e-12
  timing: custom
  h_total: 100
  v_total: 10
