terrain: {source: dem.png}
brush: {preset: bad_brush.yaml}
