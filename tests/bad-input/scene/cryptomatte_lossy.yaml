terrain: {source: dem.png}
output:
  cryptomatte: [stroke]
  compression: b44
