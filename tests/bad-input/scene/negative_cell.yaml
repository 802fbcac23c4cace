terrain: {source: dem.png, cell_size: -3}
