// Writes the benchmark shot's triangle mesh (OBJ, through OpenMesh) and camera (JSON) for
// bench/freestyle/render_freestyle.py. Usage: tsun_bench_export OUT.obj OUT.json
#include <fmt/format.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <fstream>

#include "bench_shot.h"

int main(int argc, char** argv) {
  using namespace tsun;
  if (argc != 3) {
    fmt::print(stderr, "usage: tsun_bench_export OUT.obj OUT.json\n");
    return 2;
  }
  bench::BenchShot s;
  OpenMesh::TriMesh_ArrayKernelT<> om;
  std::vector<OpenMesh::VertexHandle> vh;
  for (const V3f& p : s.terrain.mesh.positions) vh.push_back(om.add_vertex({p.x, p.y, p.z}));
  for (const auto& t : s.terrain.mesh.triangles) om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
  if (!OpenMesh::IO::write_mesh(om, argv[1])) {
    fmt::print(stderr, "cannot write {}\n", argv[1]);
    return 1;
  }
  CameraPose c = s.shot.camera_pose(1);
  std::ofstream(argv[2]) << fmt::format(
      "{{\"position\": [{}, {}, {}], \"look_at\": [{}, {}, {}], \"fov\": {}, \"width\": {}, "
      "\"height\": {}, "
      "\"triangles\": {}}}\n",
      c.position.x, c.position.y, c.position.z, c.look_at.x, c.look_at.y, c.look_at.z, c.fov,
      s.scene.render.width, s.scene.render.height, s.terrain.mesh.triangles.size());
  return 0;
}
