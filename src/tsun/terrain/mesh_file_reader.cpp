// Meshes through OpenMesh: OBJ, PLY, OFF, STL (ASCII and binary). OpenMesh drops faces with bad
// indices but does not look at coordinates, so non-finite positions and zero-area faces are
// checked here.
#include <fmt/format.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tsun/core/path.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/readers.h"

namespace tsun {
namespace {

using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// OBJ is text, so a bad coordinate can be pointed at: find the first vertex line with a
// non-finite number.
void check_obj_coordinates(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    const char* p = line.c_str() + 1;
    for (int k = 0; k < 3; ++k) {
      while (*p == ' ' || *p == '\t') ++p;
      const char* start = p;
      char* end = nullptr;
      double v = std::strtod(p, &end);
      if (end == p) break;
      if (!std::isfinite(v))
        throw InputError({path, line_no, int(start - line.c_str()) + 1},
                         fmt::format("vertex coordinate '{}' is not a finite number",
                                     std::string(start, static_cast<const char*>(end))));
      p = end;
    }
  }
}

}  // namespace

TerrainData read_mesh_file(const TerrainSettings& t, const Log& /*log*/) {
  const SourceLocation file{t.source, 0, 0};
  if (!std::filesystem::is_regular_file(t.source)) throw InputError(file, "no such file");
  if (lower_extension(t.source) == ".obj") check_obj_coordinates(t.source);
  OMesh om;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(om, t.source, options))
    throw InputError(file, "OpenMesh cannot read this mesh (corrupt, truncated or unsupported)");
  om.garbage_collection();

  TerrainData d;
  d.format = fmt::format("mesh ({})", lower_extension(t.source).substr(1));
  PolygonMesh& m = d.mesh;
  m.positions.reserve(om.n_vertices());
  for (auto vh : om.vertices()) {
    auto p = om.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw InputError(file, fmt::format("vertex {} has a non-finite coordinate", vh.idx()));
    if (t.up == UpAxis::Z)
      m.positions.emplace_back(p[0], p[2], -p[1]);
    else
      m.positions.emplace_back(p[0], p[1], p[2]);
  }
  for (auto fh : om.faces()) {
    std::vector<int> face;
    for (auto vh : om.fv_range(fh)) face.push_back(vh.idx());
    // Newell's normal: zero for a polygon with no area.
    V3d n(0);
    for (size_t i = 0; i < face.size(); ++i) {
      V3d a = to_d(m.positions[face[i]]), b = to_d(m.positions[face[(i + 1) % face.size()]]);
      n += V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    if (face.size() < 3 || !(n.length2() > 0)) {
      ++d.degenerate_faces_removed;
      continue;
    }
    m.face_sizes.push_back(int(face.size()));
    m.face_indices.insert(m.face_indices.end(), face.begin(), face.end());
  }
  if (m.face_sizes.empty())
    throw InputError(file, d.degenerate_faces_removed
                               ? "every face of the mesh has zero area"
                               : "the mesh has no faces (a point cloud cannot be painted)");
  return d;
}

}  // namespace tsun
