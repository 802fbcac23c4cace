// Where tsun keeps what it works out once and reads back: the surface analysis of a terrain and
// the paper sheet of a shot. Caches are rebuilt when missing, stale or corrupt, so the folder
// may be emptied at any time.
#pragma once
#include <string>

namespace tsun {

// What a cache file on disk turned out to be.
enum class CacheState { Valid, Missing, Stale, Corrupt };

// $TSUN_CACHE_DIR, else ~/.cache/tsun, else a private 0700 folder of this user in the temporary
// folder (tsun-cache-UID; refused if another user made it, or made it a link or opened it to
// others). Not made here: a cache's writer makes it.
std::string default_cache_folder();

// Where a render keeps what its shot makes once (the meshed terrain, the paper sheet, the shadow
// map):
// $TSUN_SHOT_CACHE_DIR if set ("none": nowhere, made by each process; for shared storage slower
// to read than they are to make), else beside the surface cache (the folder of
// `surface_cache_file` when the command line gave one, that folder itself when it gave a folder,
// else default_cache_folder()). "" for nowhere.
std::string shot_cache_folder(const std::string& surface_cache_file);

}  // namespace tsun
