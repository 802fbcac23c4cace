terrain: {source: ../scene/dem.png}
camera: {file: gltf_time_1e30.gltf}
