// The plumbing the caches share (surface analysis, paper sheet, shadow map): a file read at an
// offset, a cache file written whole from blocks, its folder made when missing.
#pragma once
#include <sys/types.h>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tsun/core/cache_folder.h"
#include "tsun/core/log.h"

namespace tsun {

// A file open for reading, closed when done; fd < 0 if it could not be opened.
class CacheFileReader {
 public:
  explicit CacheFileReader(const std::string& path);
  ~CacheFileReader();
  CacheFileReader(const CacheFileReader&) = delete;
  CacheFileReader& operator=(const CacheFileReader&) = delete;

  bool open() const { return fd_ >= 0; }
  long long size() const { return size_; }  // -1 when unknown
  // Reads `bytes` at `offset` (from any thread); how many it got, fewer at the end of the file.
  size_t read_at(void* data, size_t bytes, off_t offset) const;

 private:
  int fd_ = -1;
  long long size_ = -1;
};

// Reads a cache's fixed-size header from the file's start and checks its first 8 bytes against
// `magic`: "" when both are there, else why not ("truncated", "not a tsun <what>").
std::string read_cache_header(const CacheFileReader& in, void* header, size_t bytes,
                              const char (&magic)[8], const std::string& what);

// What a shot cache's header says of its file: Valid when its magic, format version and key are
// this build's (the header is then read into `h`, whose `version` and `key` fields are checked);
// Missing when there is no file; Stale, with `made_for` (what another key was made for) or the
// format it has; Corrupt with why.
struct CacheHeaderCheck {
  CacheState state = CacheState::Missing;
  std::string why;
};
template <typename Header>
CacheHeaderCheck check_cache_header(const CacheFileReader& in, Header& h, const char (&magic)[8],
                                    const std::string& what, uint32_t version, uint64_t key,
                                    const std::string& made_for) {
  if (!in.open()) return {};
  if (std::string why = read_cache_header(in, &h, sizeof h, magic, what); !why.empty())
    return {CacheState::Corrupt, why};
  if (h.version != version)
    return {CacheState::Stale, "format " + std::to_string(h.version) + ", this tsun writes " +
                                   std::to_string(version)};
  if (h.key != key) return {CacheState::Stale, made_for};
  return {CacheState::Valid, {}};
}

// What became of a shot cache's file, said on the log: "<thing> from PATH" when it was used,
// "making the <thing> into PATH" when it was missing, a warning when stale or corrupt.
void say_cache_state(const Log& log, const std::string& thing, const std::string& path,
                     CacheState state, const std::string& why);

// Runs `write` (a shot cache's write_*_cache); a Failure (a read-only or full cache folder) is a
// warning on the log, since it costs later processes time, not this one its frame.
void keep_in_cache(const Log& log, const std::string& thing, const std::function<void()>& write);

// Makes the folder `path` goes in when it is missing. Throws Failure naming it.
void make_cache_folder_for(const std::string& path);

// Writes the blocks one after another to `path` (under a temporary name, renamed into place;
// write_atomically), making its folder first. `what` names the file in errors ("the paper
// cache"). Throws Failure.
void write_cache_file(const std::string& path, const std::string& what,
                      const std::vector<std::pair<const void*, size_t>>& blocks);

}  // namespace tsun
