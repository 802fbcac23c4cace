// Who touches whom on the terrain mesh, from OpenMesh's halfedge topology: the faces across
// each edge of a face and each vertex's one-ring. Faces OpenMesh refuses (non-manifold, or
// repeating a vertex) are left out and counted.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "tsun/terrain/mesh.h"

namespace tsun {

struct MeshTopology {
  // For face f and k = 0, 1, 2: the face across its edge (v_k, v_k+1), or -1 at a border or
  // next to a left-out face.
  std::vector<std::array<int32_t, 3>> across;
  // One-ring of vertex v: ring[ring_start[v] .. ring_start[v + 1]).
  std::vector<uint32_t> ring_start;
  std::vector<int32_t> ring;
  std::vector<uint8_t> face_ok;  // 0 for the faces left out
  size_t skipped_faces = 0;
};

MeshTopology build_topology(const TriangleMesh& mesh);

}  // namespace tsun
