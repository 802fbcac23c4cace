#include "tsun/core/budget.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace tsun {
namespace {

double from_environment(const char* name, double fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v, &end);
  return end && *end == '\0' && x > 0 && std::isfinite(x) ? x : fallback;
}

}  // namespace

double max_memory_mb() {
  return from_environment("TSUN_MAX_MEMORY_MB", 8192);
}

double max_work() {
  return from_environment("TSUN_MAX_WORK", 1e9);
}

std::string memory_limit_text(double needed_mb) {
  return fmt::format(
      "about {:.0f} MB, more than the limit of {:.0f} MB (TSUN_MAX_MEMORY_MB); "
      "raise it with TSUN_MAX_MEMORY_MB={:.0f}",
      needed_mb, max_memory_mb(), std::ceil(needed_mb));
}

std::string work_limit_text(double needed) {
  return fmt::format(
      "about {:.3g} steps, more than the limit of {:.3g} (TSUN_MAX_WORK); raise it "
      "with TSUN_MAX_WORK={:.3g}",
      needed, max_work(), needed * 1.01);
}

}  // namespace tsun
