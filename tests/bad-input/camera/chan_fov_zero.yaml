terrain: {source: ../scene/dem.png}
camera: {file: chan_fov_zero.chan}
