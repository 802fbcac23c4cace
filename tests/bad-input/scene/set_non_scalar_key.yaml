terrain: {source: dem.png}
