terrain: {source: ../scene/dem.png}
camera: {file: chan_frame_1e300.chan}
