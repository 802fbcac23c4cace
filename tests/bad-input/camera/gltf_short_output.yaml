terrain: {source: ../scene/dem.png}
camera: {file: gltf_short_output.gltf}
