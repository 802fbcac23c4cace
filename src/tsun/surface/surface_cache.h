// The surface analysis on disk: one binary file per terrain and analysis parameters, which
// `tsun prepare` writes and `tsun render` reads, so a farm analyses a terrain once. The file
// is versioned, keyed (terrain content + parameters) and checksummed: a stale one is rebuilt,
// a corrupt or truncated one is never trusted.
#pragma once
#include <cstdint>
#include <string>

#include "tsun/core/cache_folder.h"
#include "tsun/core/log.h"
#include "tsun/surface/analysis.h"

namespace tsun {

// What a cache must match: the refined mesh's content, the parameters, the format version.
uint64_t surface_cache_key(const TriangleMesh& mesh, const SurfaceParams& params);

// --cache FILE if given; a name from the key in --cache FOLDER (a folder that exists), else in
// default_cache_folder().
std::string surface_cache_path(const std::string& from_command_line, uint64_t key);

struct CacheRead {
  CacheState state = CacheState::Missing;
  std::string why;  // for Stale and Corrupt
  SurfaceAnalysis analysis;
};

// Valid only if whole (checksum), of this format and key, made for `faces` faces and `vertices`
// vertices (unless kAnyFaceCount) and sound in every field (neighbours within the mesh, levels
// within the tree, finite numbers); anything else is Corrupt, never indexed. The analysis read
// is not yet prepared for tracing (prepare_tracing, with its mesh).
constexpr size_t kAnyFaceCount = ~size_t(0);
CacheRead read_surface_cache(const std::string& path, uint64_t key, size_t faces = kAnyFaceCount,
                             size_t vertices = kAnyFaceCount);

// The cache's own key (from its header), to read a cache without knowing its terrain; 0 when
// it is not a tsun surface cache.
uint64_t surface_cache_file_key(const std::string& path);

// Written under a temporary name and renamed into place; the folder is made if missing.
void write_surface_cache(const std::string& path, uint64_t key, const SurfaceAnalysis& analysis);

// The analysis from a valid cache, or made afresh and cached (saying why on the log, and
// reporting its progress to `progress` when given), ready for tracing.
SurfaceAnalysis cached_surface_analysis(const TriangleMesh& mesh, const SurfaceParams& params,
                                        const std::string& path, const Log& log,
                                        const AnalysisProgress& progress = {});

}  // namespace tsun
