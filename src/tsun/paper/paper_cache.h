// The paper sheet on disk. A sheet depends only on the paper's parameters, the frame's size and
// the seed, so every frame of a shot has the same one; making it is about a tenth of a 1080p
// outline frame's whole command (fibres, blotches and eight direction weights per papel), and
// a farm renders one frame per task. The first task writes it, the others read it back. The
// file is keyed (parameters, size, seed, and the values of a small sheet made by this build, so
// a change to how paper is made changes the key) and checksummed plane by plane: a stale or
// corrupt one is made again, never trusted.
#pragma once
#include <cstdint>
#include <string>

#include "tsun/core/cache_folder.h"
#include "tsun/core/log.h"
#include "tsun/paper/paper_sheet.h"

namespace tsun {

uint64_t paper_cache_key(const PaperParams& params, int width, int height, uint64_t seed);

// paper-KEY.tpaper in `folder`.
std::string paper_cache_path(const std::string& folder, uint64_t key);

struct PaperCacheRead {
  CacheState state = CacheState::Missing;
  std::string why;  // for Stale and Corrupt
  PaperSheet sheet;
};

// Valid only if whole (every plane's checksum), of this format and key, and of this size.
PaperCacheRead read_paper_cache(const std::string& path, uint64_t key, int width, int height);

// What a file's header says it holds (for `tsun info`); key 0 when it is not a tsun paper cache.
struct PaperCacheHeader {
  uint64_t key = 0;
  int width = 0, height = 0;
};
PaperCacheHeader paper_cache_file_header(const std::string& path);

// Written under a temporary name and renamed into place; the folder is made if missing.
void write_paper_cache(const std::string& path, uint64_t key, const PaperSheet& sheet);

// The sheet from a valid cache in `folder`, or made (make_paper) and cached there, saying so on
// the log. The same sheet either way, to the bit. A cache that cannot be written is a warning on
// the log, not an error: the sheet made is used.
PaperSheet cached_paper(const PaperParams& params, int width, int height, uint64_t seed,
                        const std::string& folder, const Log& log);

}  // namespace tsun
