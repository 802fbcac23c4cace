#include "stats_json.h"

#include <fmt/format.h>

#include <time.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tsun/core/error.h"
#include "tsun/output/atomic_file.h"

namespace tsun {

double seconds_since_process_start() {
  std::ifstream in("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The command name (field 2) may hold spaces and parentheses: count fields after the last ')'.
  const size_t close = text.rfind(')');
  if (close == std::string::npos) return NAN;
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i)
    if (i == 22) {
      const double ticks = std::strtod(field.c_str(), nullptr);
      timespec now{};
      if (clock_gettime(CLOCK_BOOTTIME, &now) != 0) return NAN;
      const double s = double(now.tv_sec) + now.tv_nsec * 1e-9 - ticks / sysconf(_SC_CLK_TCK);
      return s >= 0 ? s : NAN;
    }
  return NAN;
}

void write_stats(const std::string& path, const nlohmann::json& stats) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp);
    out << stats.dump(2) << "\n";
    if (!out) throw Failure(fmt::format("{}: cannot write", path));
  });
}

}  // namespace tsun
