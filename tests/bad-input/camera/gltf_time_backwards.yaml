terrain: {source: ../scene/dem.png}
camera: {file: gltf_time_backwards.gltf}
