terrain: {source: ../scene/dem.png}
camera: {file: chan_frame_2e9.chan}
