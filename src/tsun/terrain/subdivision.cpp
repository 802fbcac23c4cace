#include "tsun/terrain/subdivision.h"

#include <fmt/format.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <memory>

#include "tsun/scene/scene.h"

namespace tsun {
namespace {

using namespace OpenSubdiv;

struct Vertex {
  V3f p;
  void Clear(void* = nullptr) { p = V3f(0); }
  void AddWithWeight(const Vertex& src, float w) { p += src.p * w; }
};

// OpenSubdiv reports through a callback; keep the message for our own error.
void osd_error(Far::ErrorType, const char* message) {
  throw InputError(fmt::format("OpenSubdiv refused the terrain mesh: {}", message));
}

}  // namespace

double predict_subdivision_bytes(const PolygonMesh& mesh, int level) {
  // Each level multiplies faces by 4 (triangles and quads alike; an n-gon becomes n quads at the
  // first level). Far keeps every level: about 120 bytes per face and per vertex of topology.
  double faces = 0;
  for (int n : mesh.face_sizes) faces += n == 3 || n == 4 ? 1 : n / 4.0;
  double total_faces = 0, f = faces;
  for (int l = 0; l <= level; ++l, f *= 4) total_faces += f;
  double last_faces = faces * std::pow(4.0, level);
  // topology of all levels + last-level positions (12 B/vertex, ~1 vertex per face) +
  // our triangles (2 per quad, 12 B each) with normals.
  return total_faces * 120.0 + last_faces * (12.0 + 2 * 24.0 + 24.0);
}

PolygonMesh subdivide(PolygonMesh mesh, const TerrainSettings& settings) {
  const int level = settings.subdivision_level;
  if (level == 0) return mesh;
  double mb = predict_subdivision_bytes(mesh, level) / (1024.0 * 1024.0);
  if (mb > settings.subdivision_max_memory_mb)
    throw InputError(fmt::format(
        "terrain.subdivision.level {} would need about {:.0f} MB for {} faces, more than "
        "terrain.subdivision.max_memory_mb = {:.0f}; lower the level or raise the limit",
        level, mb, mesh.face_sizes.size(), settings.subdivision_max_memory_mb));

  Sdc::SchemeType scheme = mesh.all_triangles() ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  if (settings.subdivision_scheme == SubdivisionScheme::Loop) {
    if (!mesh.all_triangles())
      throw InputError(
          "terrain.subdivision.scheme loop needs an all-triangle mesh; this one has "
          "quads or larger polygons (use catmark or auto)");
    scheme = Sdc::SCHEME_LOOP;
  } else if (settings.subdivision_scheme == SubdivisionScheme::Catmark) {
    scheme = Sdc::SCHEME_CATMARK;
  }

  Far::SetErrorCallback(osd_error);
  Far::TopologyDescriptor desc;
  desc.numVertices = int(mesh.positions.size());
  desc.numFaces = int(mesh.face_sizes.size());
  desc.numVertsPerFace = mesh.face_sizes.data();
  desc.vertIndicesPerFace = mesh.face_indices.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  std::unique_ptr<Far::TopologyRefiner> refiner(
      Factory::Create(desc, Factory::Options(scheme, sdc)));
  if (!refiner) throw InputError("OpenSubdiv could not build the terrain's topology");
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(level));

  // Interpolate positions level by level.
  std::vector<Vertex> src(mesh.positions.size());
  for (size_t i = 0; i < src.size(); ++i) src[i].p = mesh.positions[i];
  Far::PrimvarRefiner primvar(*refiner);
  for (int l = 1; l <= level; ++l) {
    std::vector<Vertex> dst(refiner->GetLevel(l).GetNumVertices());
    Vertex* from = src.data();
    Vertex* to = dst.data();
    primvar.Interpolate(l, from, to);
    src = std::move(dst);
  }
  const Far::TopologyLevel& last = refiner->GetLevel(level);
  PolygonMesh out;
  out.positions.resize(src.size());
  for (size_t i = 0; i < src.size(); ++i) out.positions[i] = src[i].p;
  // Sized once: grown by doubling, the lists were copied over and over (27 M indices at level 2).
  out.face_sizes.reserve(size_t(last.GetNumFaces()));
  out.face_indices.reserve(size_t(last.GetNumFaceVertices()));
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    Far::ConstIndexArray fv = last.GetFaceVertices(f);
    out.face_sizes.push_back(fv.size());
    for (int k = 0; k < fv.size(); ++k) out.face_indices.push_back(fv[k]);
  }
  return out;
}

}  // namespace tsun
