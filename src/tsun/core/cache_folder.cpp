#include "tsun/core/cache_folder.h"

#include <fmt/format.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "tsun/core/error.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

// Without $TSUN_CACHE_DIR or $HOME the cache goes to the temporary folder, which every user
// shares: one folder per user, made 0700, and refused if someone else made it first (or made it
// a link, or opened it to others), since a cache planted there would be read.
fs::path private_temp_folder() {
  const fs::path folder = fs::temp_directory_path() / fmt::format("tsun-cache-{}", ::geteuid());
  if (::mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST)
    throw Failure(
        fmt::format("{}: cannot make the cache folder: {}", folder.string(), std::strerror(errno)));
  struct stat st {};
  if (::lstat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid() ||
      (st.st_mode & 077) != 0)
    throw Failure(
        fmt::format("{}: the cache folder is not a private folder of this user (a link, "
                    "another user's, or open to others); remove it or set "
                    "TSUN_CACHE_DIR",
                    folder.string()));
  return folder;
}

}  // namespace

std::string default_cache_folder() {
  if (const char* dir = std::getenv("TSUN_CACHE_DIR"); dir && *dir) return dir;
  if (const char* home = std::getenv("HOME"); home && *home)
    return (fs::path(home) / ".cache" / "tsun").string();
  return private_temp_folder().string();
}

std::string shot_cache_folder(const std::string& surface_cache_file) {
  if (const char* dir = std::getenv("TSUN_SHOT_CACHE_DIR"); dir && *dir)
    return std::string(dir) == "none" ? "" : dir;
  if (surface_cache_file.empty()) return default_cache_folder();
  std::error_code ec;
  if (fs::is_directory(surface_cache_file, ec)) return surface_cache_file;  // --cache FOLDER
  const fs::path folder = fs::path(surface_cache_file).parent_path();
  return folder.empty() ? "." : folder.string();
}

}  // namespace tsun
