terrain: {source: ../scene/dem.png}
camera: {file: gltf_yfov_zero.gltf}
