terrain: {source: dem.png}
render:
  frames: 24-1
