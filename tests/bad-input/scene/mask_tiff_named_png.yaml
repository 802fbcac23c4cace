terrain: {source: dem.png}
styles: [{style: hemp_fiber, mask: tiff_mask.png}]
