// The shadow map on disk, beside the paper sheet (core/cache_folder.h's shot cache). The map
// depends only on the terrain and the light, so every frame of a shot, and every farm task of
// it, has the same one; making it walks every triangle (1 s at 13 M triangles). The file is
// keyed (the mesh's content, the light, the size, and the map of a small mesh made by this
// build, so a change to how maps are made changes the key) and checksummed; a stale or corrupt
// one is made again, never trusted.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "tsun/core/cache_folder.h"
#include "tsun/core/log.h"
#include "tsun/view/shadow_map.h"

namespace tsun {

uint64_t shadow_cache_key(const TriangleMesh& mesh, const V3d& towards_light, int size);

// shadow-KEY.tshadow in `folder`.
std::string shadow_cache_path(const std::string& folder, uint64_t key);

struct ShadowCacheRead {
  CacheState state = CacheState::Missing;
  std::string why;  // for Stale and Corrupt
  std::shared_ptr<const ShadowMap> map;
};
ShadowCacheRead read_shadow_cache(const std::string& path, uint64_t key);

// The key a file's header says it was made for (for `tsun info`); 0 when it is not a tsun shadow
// cache.
uint64_t shadow_cache_file_key(const std::string& path);

// Written under a temporary name and renamed into place; the folder is made if missing.
void write_shadow_cache(const std::string& path, uint64_t key, const ShadowMap& map);

// The map from a valid cache in `folder`, or made and cached there, saying so on the log. The
// same map either way, to the bit. A cache that cannot be written is a warning on the log.
std::shared_ptr<const ShadowMap> cached_shadow_map(const TriangleMesh& mesh,
                                                   const V3d& towards_light, int size,
                                                   const std::string& folder, const Log& log);

}  // namespace tsun
