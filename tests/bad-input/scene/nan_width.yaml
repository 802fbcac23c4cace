terrain: {source: dem.png}
render:
  width: .nan
