// A terrain ready for frames: read, refined, triangulated, with its edge list.
#pragma once
#include "tsun/terrain/registry.h"

namespace tsun {

struct Terrain {
  TerrainData source;  // what the reader found (the mesh inside is the unrefined one)
  TriangleMesh mesh;
  MeshEdges edges;
  // Where the loading went: reading the file, OpenSubdiv's refinement, and making the
  // triangle mesh and its edges.
  struct Seconds {
    double read = 0, subdivide = 0, mesh = 0;
  } seconds;
  bool from_cache = false;  // read back from its cache (terrain_cache.h), not loaded
};

Terrain load_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                     const Log& log);

}  // namespace tsun
