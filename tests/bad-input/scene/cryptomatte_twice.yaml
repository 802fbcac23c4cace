terrain: {source: dem.png}
output: {cryptomatte: [style, style]}
