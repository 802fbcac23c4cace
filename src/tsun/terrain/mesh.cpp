#include "tsun/terrain/mesh.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>

namespace tsun {

bool PolygonMesh::all_triangles() const {
  return std::all_of(face_sizes.begin(), face_sizes.end(), [](int n) { return n == 3; });
}
bool PolygonMesh::all_quads() const {
  return std::all_of(face_sizes.begin(), face_sizes.end(), [](int n) { return n == 4; });
}

TriangleMesh triangulate(const PolygonMesh& mesh, MeshReport* report) {
  TriangleMesh out;
  size_t degenerate = 0;
  size_t offset = 0;
  out.triangles.reserve(mesh.face_sizes.size() * 2);
  for (int n : mesh.face_sizes) {
    const int* f = mesh.face_indices.data() + offset;
    offset += n;
    for (int k = 1; k + 1 < n; ++k) {
      std::array<int, 3> t{f[0], f[k], f[k + 1]};
      const V3f& a = mesh.positions[t[0]];
      V3f cross = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
      // Zero area (repeated or collinear vertices) has no normal: such faces only cause NaNs.
      if (!(cross.length2() > 0) || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++degenerate;
        continue;
      }
      out.triangles.push_back(t);
    }
  }
  // Keep only the vertices the triangles use, in their original order.
  std::vector<int> remap(mesh.positions.size(), -1);
  for (const auto& t : out.triangles)
    for (int v : t) remap[v] = 0;
  for (size_t i = 0; i < remap.size(); ++i)
    if (remap[i] == 0) {
      remap[i] = int(out.positions.size());
      out.positions.push_back(mesh.positions[i]);
    }
  for (auto& t : out.triangles)
    for (int& v : t) v = remap[v];
  if (report) {
    report->degenerate_faces_removed += degenerate;
    report->unused_vertices_removed += mesh.positions.size() - out.positions.size();
  }

  out.face_normals.resize(out.triangles.size());
  tbb::parallel_for(size_t(0), out.triangles.size(), [&](size_t i) {
    const auto& t = out.triangles[i];
    V3f c = (out.positions[t[1]] - out.positions[t[0]])
                .cross(out.positions[t[2]] - out.positions[t[0]]);
    out.face_normals[i] = c.normalized();
  });
  // Area-weighted vertex normals, summed in face order so the result never depends on threads.
  std::vector<V3d> sum(out.positions.size(), V3d(0));
  for (const auto& t : out.triangles) {
    V3d c = to_d(out.positions[t[1]] - out.positions[t[0]])
                .cross(to_d(out.positions[t[2]] - out.positions[t[0]]));
    for (int v : t) sum[v] += c;
  }
  out.vertex_normals.resize(out.positions.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    V3d n = sum[i].length2() > 0 ? sum[i].normalized() : V3d(0, 1, 0);
    out.vertex_normals[i] = V3f(float(n.x), float(n.y), float(n.z));
  }
  out.bounds.makeEmpty();
  for (const V3f& p : out.positions) out.bounds.extendBy(p);
  return out;
}

std::vector<MeshEdge> build_edges(const TriangleMesh& mesh) {
  // Each half-edge as (min vertex, max vertex, face); sorting brings the two sides together.
  struct Half {
    uint64_t key;
    int face;
    bool operator<(const Half& o) const { return key != o.key ? key < o.key : face < o.face; }
  };
  std::vector<Half> halves(mesh.triangles.size() * 3);
  tbb::parallel_for(size_t(0), mesh.triangles.size(), [&](size_t f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      uint64_t a = uint32_t(t[k]), b = uint32_t(t[(k + 1) % 3]);
      if (a > b) std::swap(a, b);
      halves[f * 3 + k] = {(a << 32) | b, int(f)};
    }
  });
  tbb::parallel_sort(halves.begin(), halves.end());
  std::vector<MeshEdge> edges;
  edges.reserve(halves.size() / 2 + 16);
  for (size_t i = 0; i < halves.size();) {
    size_t j = i + 1;
    while (j < halves.size() && halves[j].key == halves[i].key) ++j;
    int v0 = int(halves[i].key >> 32), v1 = int(halves[i].key & 0xffffffffu);
    if (j - i == 2) {
      edges.push_back({v0, v1, halves[i].face, halves[i + 1].face});
    } else {
      // A border (one face) or a non-manifold edge (three or more): each face sees a border.
      for (size_t k = i; k < j; ++k) edges.push_back({v0, v1, halves[k].face, -1});
    }
    i = j;
  }
  return edges;
}

}  // namespace tsun
