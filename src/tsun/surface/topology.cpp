#include "tsun/surface/topology.h"

#include <tbb/parallel_for.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace tsun {

MeshTopology build_topology(const TriangleMesh& mesh) {
  using OMesh = OpenMesh::TriMesh_ArrayKernelT<>;
  OMesh om;
  const size_t V = mesh.positions.size(), F = mesh.triangles.size();
  om.reserve(V, 3 * F, F);
  std::vector<OMesh::VertexHandle> vh(V);
  for (size_t v = 0; v < V; ++v) {
    const V3f& p = mesh.positions[v];
    vh[v] = om.add_vertex(OMesh::Point(p.x, p.y, p.z));
  }
  MeshTopology t;
  t.across.assign(F, {-1, -1, -1});
  t.face_ok.assign(F, 0);
  // OpenMesh numbers the faces it accepts in order; map them back to ours.
  std::vector<int32_t> ours;
  ours.reserve(F);
  for (size_t f = 0; f < F; ++f) {
    const auto& tri = mesh.triangles[f];
    OMesh::FaceHandle fh = om.add_face(vh[tri[0]], vh[tri[1]], vh[tri[2]]);
    if (!fh.is_valid()) {
      ++t.skipped_faces;
      continue;
    }
    t.face_ok[f] = 1;
    ours.push_back(int32_t(f));
  }
  // Reading the finished topology is safe from many threads.
  tbb::parallel_for(size_t(0), ours.size(), [&](size_t i) {
    const OMesh::FaceHandle fh{int(i)};
    const int32_t f = ours[i];
    const auto& tri = mesh.triangles[f];
    for (OMesh::HalfedgeHandle h : om.fh_range(fh)) {
      // The halfedge from v_k to v_k+1 names edge k.
      const int from = om.from_vertex_handle(h).idx(), to = om.to_vertex_handle(h).idx();
      int k = 0;
      while (k < 3 && !(tri[k] == from && tri[(k + 1) % 3] == to)) ++k;
      if (k == 3) continue;
      OMesh::FaceHandle other = om.opposite_face_handle(h);
      t.across[f][k] = other.is_valid() ? ours[other.idx()] : -1;
    }
  });
  t.ring_start.assign(V + 1, 0);
  tbb::parallel_for(size_t(0), V, [&](size_t v) {
    uint32_t n = 0;
    for (OMesh::VertexHandle w : om.vv_range(vh[v])) n += w.is_valid();
    t.ring_start[v + 1] = n;
  });
  for (size_t v = 0; v < V; ++v) t.ring_start[v + 1] += t.ring_start[v];
  t.ring.resize(t.ring_start[V]);
  tbb::parallel_for(size_t(0), V, [&](size_t v) {
    uint32_t i = t.ring_start[v];
    for (OMesh::VertexHandle w : om.vv_range(vh[v])) t.ring[i++] = w.idx();
  });
  return t;
}

}  // namespace tsun
