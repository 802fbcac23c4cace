#include "tsun/terrain/mesh.h"

#include <tbb/parallel_for.h>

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
  // Serial where the order is the result (the triangles, the vertices kept, the normals' sums),
  // parallel elsewhere; the serial loops' fresh pages are faulted in on every thread first
  // (fault_in_parallel): at 32 M triangles they were most of this function's time.
  TriangleMesh out;
  size_t degenerate = 0;
  size_t offset = 0;
  size_t most = 0;  // triangles, before the degenerate ones are dropped
  for (int n : mesh.face_sizes) most += size_t(std::max(n - 2, 0));
  out.triangles.reserve(most);
  fault_in_parallel(out.triangles.data(), most * sizeof(out.triangles[0]));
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
  // Keep only the vertices the triangles use, in their original order: marked, then numbered
  // by blocks (each block's count, then its place after the blocks before it).
  const size_t vertices = mesh.positions.size();
  ZeroPagesVector<int> remap(vertices);  // 1 where used, then the new index
  fault_in_parallel(remap.data(), vertices * sizeof(int));
  for (const auto& t : out.triangles)
    for (int v : t) remap[size_t(v)] = 1;
  constexpr size_t kBlock = 1 << 16;
  const size_t blocks = (vertices + kBlock - 1) / kBlock;
  std::vector<size_t> block_start(blocks + 1, 0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    size_t used = 0;
    for (size_t i = b * kBlock; i < std::min(vertices, (b + 1) * kBlock); ++i) used += remap[i];
    block_start[b + 1] = used;
  });
  for (size_t b = 0; b < blocks; ++b) block_start[b + 1] += block_start[b];
  out.positions.resize(block_start[blocks]);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    size_t next = block_start[b];
    for (size_t i = b * kBlock; i < std::min(vertices, (b + 1) * kBlock); ++i)
      if (remap[i]) {
        remap[i] = int(next);
        out.positions[next++] = mesh.positions[i];
      }
  });
  tbb::parallel_for(size_t(0), out.triangles.size(), [&](size_t i) {
    for (int& v : out.triangles[i]) v = remap[size_t(v)];
  });
  if (report) {
    report->degenerate_faces_removed += degenerate;
    report->unused_vertices_removed += vertices - out.positions.size();
  }

  out.face_normals.resize(out.triangles.size());
  tbb::parallel_for(size_t(0), out.triangles.size(), [&](size_t i) {
    const auto& t = out.triangles[i];
    V3f c = (out.positions[t[1]] - out.positions[t[0]])
                .cross(out.positions[t[2]] - out.positions[t[0]]);
    out.face_normals[i] = c.normalized();
  });
  // Area-weighted vertex normals, summed in face order so the result never depends on threads.
  ZeroPagesVector<V3d> sum(out.positions.size());
  fault_in_parallel(sum.data(), sum.size() * sizeof(V3d));
  for (const auto& t : out.triangles) {
    V3d c = to_d(out.positions[t[1]] - out.positions[t[0]])
                .cross(to_d(out.positions[t[2]] - out.positions[t[0]]));
    for (int v : t) sum[v] += c;
  }
  out.vertex_normals.resize(out.positions.size());
  tbb::parallel_for(size_t(0), sum.size(), [&](size_t i) {
    V3d n = sum[i].length2() > 0 ? sum[i].normalized() : V3d(0, 1, 0);
    out.vertex_normals[i] = V3f(float(n.x), float(n.y), float(n.z));
  });
  // The bounds by blocks (a minimum and a maximum are the same in any order).
  std::vector<Box3f> block_bounds((out.positions.size() + kBlock - 1) / kBlock);
  tbb::parallel_for(size_t(0), block_bounds.size(), [&](size_t b) {
    block_bounds[b].makeEmpty();
    for (size_t i = b * kBlock; i < std::min(out.positions.size(), (b + 1) * kBlock); ++i)
      block_bounds[b].extendBy(out.positions[i]);
  });
  out.bounds.makeEmpty();
  for (const Box3f& b : block_bounds) out.bounds.extendBy(b);
  return out;
}

MeshEdges build_edges(const TriangleMesh& mesh) {
  // Each half-edge as (min vertex, max vertex, face), bucketed by its min vertex (a counting
  // sort: linear, where a comparison sort of millions of half-edges was the largest cost of
  // loading a terrain), then each small bucket sorted by (max vertex, face). Edges come out
  // ordered by (v0, v1), the faces of each in face order.
  const size_t vertices = mesh.positions.size();
  std::vector<uint32_t> bucket_start(vertices + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++bucket_start[size_t(std::min(t[k], t[(k + 1) % 3])) + 1];
  for (size_t v = 0; v < vertices; ++v) bucket_start[v + 1] += bucket_start[v];
  struct Half {
    int other;  // the max vertex
    int face;
    bool operator<(const Half& o) const {
      return other != o.other ? other < o.other : face < o.face;
    }
  };
  ZeroPagesVector<Half> halves(bucket_start[vertices]);            // each written once below
  fault_in_parallel(halves.data(), halves.size() * sizeof(Half));  // before the serial fill
  {
    std::vector<uint32_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      const auto& t = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        int a = t[k], b = t[(k + 1) % 3];
        if (a > b) std::swap(a, b);
        halves[fill[size_t(a)]++] = {b, int(f)};
      }
    }
  }
  tbb::parallel_for(size_t(0), vertices, [&](size_t v) {
    // Faces went in in increasing order, so a stable sort by the other vertex would do; the
    // full key keeps it obviously right.
    std::sort(halves.begin() + bucket_start[v], halves.begin() + bucket_start[v + 1]);
  });
  // The edges of each block of vertices are counted, then written at their block's place, the
  // blocks in parallel: the same list, in the same order, as one pass over the vertices, with
  // its fresh pages faulted in by every thread (they were most of this function's time).
  const auto for_each_edge = [&](size_t v, auto&& edge) {
    const size_t end = bucket_start[v + 1];
    for (size_t i = bucket_start[v]; i < end;) {
      size_t j = i + 1;
      while (j < end && halves[j].other == halves[i].other) ++j;
      const int v0 = int(v), v1 = halves[i].other;
      if (j - i == 2) {
        edge(MeshEdge{v0, v1, halves[i].face, halves[i + 1].face});
      } else {
        // A border (one face) or a non-manifold edge (three or more): each face sees a border.
        for (size_t k = i; k < j; ++k) edge(MeshEdge{v0, v1, halves[k].face, -1});
      }
      i = j;
    }
  };
  constexpr size_t kBlock = 1024;
  const size_t blocks = (vertices + kBlock - 1) / kBlock;
  const auto for_each_edge_of_block = [&](size_t b, auto&& edge) {
    for (size_t v = b * kBlock; v < std::min(vertices, (b + 1) * kBlock); ++v)
      for_each_edge(v, edge);
  };
  std::vector<size_t> block_start(blocks + 1, 0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    size_t count = 0;
    for_each_edge_of_block(b, [&](const MeshEdge&) { ++count; });
    block_start[b + 1] = count;
  });
  for (size_t b = 0; b < blocks; ++b) block_start[b + 1] += block_start[b];
  MeshEdges edges(block_start[blocks]);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    size_t at = block_start[b];
    for_each_edge_of_block(b, [&](const MeshEdge& e) { edges[at++] = e; });
  });
  return edges;
}

}  // namespace tsun
