#include "tsun/core/config_path.h"

#include <filesystem>
#include <vector>

namespace tsun {
namespace fs = std::filesystem;
namespace {

std::vector<fs::path> config_folders() {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path().parent_path() / "share/tsun/config");
  out.push_back(fs::path(TSUN_SOURCE_DIR) / "config");
  return out;
}

}  // namespace

// The error_code overloads: a name the file system refuses (too long, say) is not there, and the
// caller reports it where the name was written; the throwing ones would end with no location.
std::string find_config_file(const std::string& relative) {
  std::error_code ec;
  for (const fs::path& f : config_folders())
    if (fs::is_regular_file(f / relative, ec)) return (f / relative).string();
  return {};
}

std::string find_config_folder(const std::string& relative) {
  std::error_code ec;
  for (const fs::path& f : config_folders())
    if (fs::is_directory(f / relative, ec)) return (f / relative).string();
  return {};
}

}  // namespace tsun
