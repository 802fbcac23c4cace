terrain: {source: dem.png}
rendr: {width: 10}
