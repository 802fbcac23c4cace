#include "tsun/core/hash.h"

#include <cstring>

#include <fmt/format.h>

namespace tsun {
std::string ContentHash::hex() const {
  return fmt::format("{:016x}", value_);
}
uint64_t checksum64(const void* data, size_t size, uint64_t seed) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  uint64_t h = seed ^ 0x9e3779b97f4a7c15ull ^ size;
  size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    uint64_t w;
    std::memcpy(&w, bytes + i, 8);
    h = (h ^ (w * 0xff51afd7ed558ccdull)) * 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 29;
  }
  for (; i < size; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  h ^= h >> 33;
  return h * 0xff51afd7ed558ccdull;
}

}  // namespace tsun
