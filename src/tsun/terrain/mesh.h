// Terrain geometry. Readers produce a PolygonMesh (quads from grids, whatever a mesh file has);
// subdivision refines it; the frame works on the TriangleMesh made from it.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "tsun/core/huge_pages.h"
#include "tsun/core/math.h"

namespace tsun {

struct PolygonMesh {
  std::vector<V3f> positions;
  std::vector<int> face_sizes;    // vertices per face
  std::vector<int> face_indices;  // all faces' vertex indices, concatenated
  bool all_triangles() const;
  bool all_quads() const;
};

struct TriangleMesh {
  std::vector<V3f> positions;
  std::vector<std::array<int, 3>> triangles;
  std::vector<V3f> face_normals;    // unit
  std::vector<V3f> vertex_normals;  // unit, area-weighted
  Box3f bounds;
};

// What cleaning a mesh found and did, for warnings and `tsun info`.
struct MeshReport {
  size_t degenerate_faces_removed = 0;
  size_t unused_vertices_removed = 0;
};

// Splits polygons into triangles (fans; quads along a fixed diagonal), drops zero-area
// triangles and unused vertices, and computes normals and bounds.
TriangleMesh triangulate(const PolygonMesh& mesh, MeshReport* report = nullptr);

// Every edge of a triangle mesh with the one or two faces beside it: built once per terrain,
// used every frame to find silhouettes and borders.
struct MeshEdge {
  int v0, v1;  // v0 < v1
  int f0, f1;  // f1 = -1 on a border
};
// A mesh's edges: zero pages until written, so build_edges() writes (and faults in) them on
// every thread (a 13 M triangle mesh has 20 M of them: 320 MB).
using MeshEdges = ZeroPagesVector<MeshEdge>;
MeshEdges build_edges(const TriangleMesh& mesh);

}  // namespace tsun
