terrain: {source: dem.png}
render:
  width: 0
