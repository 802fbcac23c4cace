terrain: {source: ../scene/dem.png}
camera: {file: gltf_no_camera.gltf}
