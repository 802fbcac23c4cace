terrain: {source: ../scene/dem.png}
camera: {file: chan_inf.chan}
