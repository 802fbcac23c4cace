// Uniform refinement with OpenSubdiv: Loop for all-triangle meshes, Catmark otherwise, terrain
// borders pinned (boundary edges and corners stay sharp).
#pragma once
#include "tsun/terrain/mesh.h"

namespace tsun {

struct TerrainSettings;

// Memory the refinement to `level` is expected to take, in bytes (topology of every level plus
// the positions and the triangles made from the last one).
double predict_subdivision_bytes(const PolygonMesh& mesh, int level);

// Refines to settings.subdivision_level (0: returns the mesh as it is, moved rather than copied
// when the caller moves it in). Throws InputError when the prediction passes
// settings.subdivision_max_memory_mb or the scheme does not fit the mesh.
PolygonMesh subdivide(PolygonMesh mesh, const TerrainSettings& settings);

}  // namespace tsun
