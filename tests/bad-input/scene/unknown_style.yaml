terrain: {source: dem.png}
styles: [{style: hemp}]
