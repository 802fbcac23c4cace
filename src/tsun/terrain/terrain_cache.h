// A terrain as load_terrain() makes it (its triangles, normals, bounds and edges, and what its
// reader found and warned of), kept in the shot cache (core/cache_folder.h) beside the paper
// sheet and shadow map. Every farm task of a shot otherwise decodes, refines and meshes the same
// source again: at subdivision level 2 that is 1.5 s of each task, and a 4000x4000 DEM's 4 s.
// Read back, the terrain needs no image library either, so a render can load OpenImageIO while
// its frame runs. The file is keyed by the source file's bytes, its extension, the terrain
// settings and the mesh this build makes of a small grid (so a change to the refinement or the
// meshing changes the key; a change to a reader must bump the format), and checksummed; a stale
// or corrupt one is made again, never trusted.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsun/core/cache_folder.h"
#include "tsun/core/log.h"
#include "tsun/terrain/terrain.h"

namespace tsun {

// The key of a terrain's cache; nothing when its source cannot be read (load_terrain says why).
std::optional<uint64_t> terrain_cache_key(const TerrainSettings& settings);

// terrain-KEY.tmesh in `folder`.
std::string terrain_cache_path(const std::string& folder, uint64_t key);

struct TerrainCacheRead {
  CacheState state = CacheState::Missing;
  std::string why;  // for Stale and Corrupt
  std::optional<Terrain> terrain;
  std::vector<std::string> warnings;  // what loading it said, said again on every read
};
TerrainCacheRead read_terrain_cache(const std::string& path, uint64_t key);

// The key a file's header says it was made for (for `tsun info`); 0 when it is not a tsun
// terrain cache.
uint64_t terrain_cache_file_key(const std::string& path);

// Written under a temporary name and renamed into place; the folder is made if missing.
void write_terrain_cache(const std::string& path, uint64_t key, const Terrain& terrain,
                         const std::vector<std::string>& warnings);

// load_terrain(), or its cache in `folder` ("" for none: always loaded), making the cache when
// it is missing, stale or corrupt and saying so on the log. The same terrain either way, to the
// bit; its seconds.read is the cache's read, and from_cache says which it was.
Terrain cached_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                       const std::string& folder, const Log& log);

}  // namespace tsun
