// Terrain readers, registered by file extension in one closed list built in one place.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "tsun/core/log.h"
#include "tsun/terrain/mesh.h"

namespace tsun {

struct TerrainSettings;

// What a reader returns: the polygons, plus what it knows about the source.
struct TerrainData {
  PolygonMesh mesh;
  std::string format;    // "height map", "ESRI ASCII grid", "mesh"
  int grid_columns = 0;  // for grids
  int grid_rows = 0;
  double cell_size = 0;       // for grids, metres
  size_t nodata_samples = 0;  // for grids
  size_t degenerate_faces_removed = 0;
};

using TerrainReadFn = std::function<TerrainData(const TerrainSettings&, const Log&)>;

struct TerrainReader {
  std::string name;
  std::vector<std::string> extensions;  // lower case, with the dot
  TerrainReadFn read;
};

class TerrainReaderRegistry {
 public:
  // Throws Failure on a duplicate extension: a registry is checked when it is built.
  void add(TerrainReader reader);
  const TerrainReader* find(const std::string& path) const;           // by the path's extension
  const TerrainReader* find_extension(const std::string& ext) const;  // ".png"
  bool handles(const std::string& path) const { return find(path) != nullptr; }
  const std::vector<TerrainReader>& readers() const { return readers_; }

 private:
  std::vector<TerrainReader> readers_;
};

// The readers tsun ships: height maps (OpenImageIO), ESRI ASCII grids, meshes (OpenMesh).
TerrainReaderRegistry builtin_terrain_readers();

// Reads the scene's terrain with the registered reader. Throws InputError naming the file.
TerrainData read_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                         const Log& log);

}  // namespace tsun
