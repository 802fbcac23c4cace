terrain: {source: dem.png}
styles: [{style: hemp_fiber, mask: nothing.png}]
