terrain: {source: dem.png}
styles: [{style: outline, widht: 3}]
