terrain: {source: dem.png}
output: {path: f.$F2000000000.exr}
