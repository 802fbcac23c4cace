terrain: {source: dem.png}
styles: [{style: outline}]
