terrain: [dem.png
