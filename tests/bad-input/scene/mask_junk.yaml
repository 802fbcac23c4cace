terrain: {source: dem.png}
styles: [{style: hemp_fiber, mask: junk_mask.png}]
