#include "tsun/output/atomic_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "tsun/core/error.h"

namespace tsun {
namespace fs = std::filesystem;

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  fs::path final_path(path);
  fs::path folder = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  // Hidden, with the pid: two processes rendering the same frame never share a temporary.
  fs::path tmp = folder / fmt::format(".{}.{}.tmp", final_path.filename().string(), getpid());
  try {
    write(tmp.string());
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) throw Failure(fmt::format("{}: cannot rename into place: {}", path, ec.message()));
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

}  // namespace tsun
