terrain: {source: dem.png}
render:
  [width]: 3
