terrain: {source: dem.png}
output: {path: out.png}
