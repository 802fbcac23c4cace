terrain: {source: dem.png}
render:
  frames: 1-999999999
