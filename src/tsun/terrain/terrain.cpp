#include "tsun/terrain/terrain.h"

#include <fmt/format.h>

#include <chrono>
#include <utility>

#include "tsun/scene/scene.h"
#include "tsun/terrain/subdivision.h"

namespace tsun {

Terrain load_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                     const Log& log) {
  Terrain t;
  auto last = std::chrono::steady_clock::now();
  auto lap = [&last] {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last).count();
    last = now;
    return s;
  };
  t.source = read_terrain(readers, settings, log);
  t.seconds.read = lap();
  PolygonMesh refined;
  try {
    // Moved in: at level 0 the mesh as read is the result (a copy was 0.6 s of a 4000x4000
    // DEM's load), and the frames use the refined triangles only.
    refined = subdivide(std::move(t.source.mesh), settings);
  } catch (const InputError& e) {
    throw InputError(settings.source_location, fmt::format("{}: {}", settings.source, e.what()));
  }
  t.seconds.subdivide = lap();
  MeshReport report;
  t.mesh = triangulate(refined, &report);
  if (t.mesh.triangles.empty())
    throw InputError({settings.source, 0, 0}, "the terrain has no faces with area");
  if (report.degenerate_faces_removed)
    log.warning(fmt::format("{}: removed {} zero-area triangles", settings.source,
                            report.degenerate_faces_removed));
  t.edges = build_edges(t.mesh);
  t.seconds.mesh = lap();
  return t;
}

}  // namespace tsun
