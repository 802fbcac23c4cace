terrain: {source: ../scene/dem.png}
camera: {file: gltf_yfov_4.gltf}
