#include "stats_json.h"

#include <fmt/format.h>

#include <fstream>

#include "tsun/core/error.h"
#include "tsun/output/atomic_file.h"

namespace tsun {

void write_stats(const std::string& path, const nlohmann::json& stats) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp);
    out << stats.dump(2) << "\n";
    if (!out) throw Failure(fmt::format("{}: cannot write", path));
  });
}

}  // namespace tsun
