// Which lines make the outline (thesis 7.2): silhouette edges (between a front- and a
// back-facing triangle) and border edges, and optionally sharp convex ridges facing the camera,
// chained into long paths over the mesh, then cut to the parts the depth buffer shows. How the
// lines are painted is the brush's business.
#pragma once
#include <cstdint>
#include <vector>

#include "tsun/core/math.h"
#include "tsun/scene/camera.h"
#include "tsun/terrain/mesh.h"
#include "tsun/view/view_buffers.h"

namespace tsun {

struct OutlinePath {
  uint64_t id = 0;           // from the chain's first mesh edge: stable while the line exists
  std::vector<V2f> points;   // pixels
  std::vector<float> depth;  // camera distance at each point
  bool border = false;       // on the terrain's border rather than a silhouette
  bool crease = false;       // a sharp ridge inside the surface, facing the camera
  double length() const;
};

struct OutlineOptions {
  bool silhouettes = true;
  bool borders = true;
  double visibility_tolerance = 0.01;  // relative depth slack of the visibility test
  double sample_spacing = 0.5;         // pixels between visibility samples
  // Ridges sharper than this (degrees between the faces' normals) are lines too, where both
  // faces face the camera: the bones of a form inside its silhouette. 0: none.
  double crease_angle = 0;
};

struct OutlineEdges {
  std::vector<int> silhouette;  // indices into the edge list
  std::vector<int> border;
  std::vector<int> crease;  // empty unless crease_angle > 0
};

// The silhouette, border and crease edges for a viewpoint (in edge-list order).
OutlineEdges find_outline_edges(const TriangleMesh& mesh, const MeshEdges& edges, const V3d& eye,
                                double crease_angle = 0);

// A path over the mesh: vertices[i] to vertices[i + 1] is the edge edges[i].
struct EdgeChain {
  std::vector<int> vertices;
  std::vector<int> edges;
};

// Chains of mesh vertices through the given edges: at a vertex where several edges meet, the
// chain goes on along the straightest one.
std::vector<EdgeChain> chain_edges(const TriangleMesh& mesh, const MeshEdges& edges,
                                   const std::vector<int>& selected);

std::vector<OutlinePath> find_outline_paths(const TriangleMesh& mesh, const MeshEdges& edges,
                                            const ViewCamera& camera, const ViewBuffers& view,
                                            const OutlineOptions& options);

}  // namespace tsun
