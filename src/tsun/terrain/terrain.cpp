#include "tsun/terrain/terrain.h"

#include <fmt/format.h>

#include "tsun/scene/scene.h"
#include "tsun/terrain/subdivision.h"

namespace tsun {

Terrain load_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                     const Log& log) {
  Terrain t;
  t.source = read_terrain(readers, settings, log);
  PolygonMesh refined;
  try {
    refined = subdivide(t.source.mesh, settings);
  } catch (const InputError& e) {
    throw InputError(settings.source_location, fmt::format("{}: {}", settings.source, e.what()));
  }
  MeshReport report;
  t.mesh = triangulate(refined, &report);
  if (t.mesh.triangles.empty())
    throw InputError({settings.source, 0, 0}, "the terrain has no faces with area");
  if (report.degenerate_faces_removed)
    log.warning(fmt::format("{}: removed {} zero-area triangles", settings.source,
                            report.degenerate_faces_removed));
  t.source.mesh = PolygonMesh();  // the refined triangles are what frames use
  t.edges = build_edges(t.mesh);
  return t;
}

}  // namespace tsun
