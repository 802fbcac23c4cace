terrain: {source: ../scene/dem.png}
camera: {file: chan_fraction.chan}
