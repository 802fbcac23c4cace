#include "tsun/core/hash.h"

#include <fmt/format.h>

namespace tsun {
std::string ContentHash::hex() const {
  return fmt::format("{:016x}", value_);
}
}  // namespace tsun
