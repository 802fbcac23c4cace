terrain: {source: dem.png}
camera:
  keys: [{frame: 1}]
