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

std::string find_config_file(const std::string& relative) {
  for (const fs::path& f : config_folders())
    if (fs::is_regular_file(f / relative)) return (f / relative).string();
  return {};
}

std::string find_config_folder(const std::string& relative) {
  for (const fs::path& f : config_folders())
    if (fs::is_directory(f / relative)) return (f / relative).string();
  return {};
}

}  // namespace tsun
