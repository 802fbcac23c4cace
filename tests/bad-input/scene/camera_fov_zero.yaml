terrain: {source: dem.png}
camera:
  keys: [{frame: 1, position: [0, 10, 0], look_at: [5, 0, 5], fov: 0}]
