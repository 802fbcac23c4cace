// glTF 2.0 (.gltf, .glb) through tinygltf: the first camera with its animation, and the meshes
// as a terrain. glTF is Y-up, metres, like tsun's world.
#pragma once
#include <string>

#include "tsun/scene/camera_file.h"
#include "tsun/terrain/mesh.h"

namespace tsun {

// The first perspective camera (depth first through the default scene), sampled at every frame
// its node's animation (or its parents') has a key: frame = round(time x fps), as Blender's
// exporter writes frame f at f / fps. A camera that does not move is one pose for every frame.
// Throws InputError naming the file if it has no camera.
CameraTrack read_gltf_camera(const std::string& path, double fps);

// Every triangle of every mesh in the default scene, placed by its node's transform (at rest).
PolygonMesh read_gltf_mesh(const std::string& path);

}  // namespace tsun
