terrain: {source: ../scene/dem.png}
styles: [{style: junk_style}]
