terrain: {source: dem.png}
render:
  width: [1, 2]
