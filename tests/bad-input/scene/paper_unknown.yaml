terrain: {source: dem.png}
paper: {preset: papyrus}
