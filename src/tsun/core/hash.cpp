#include "tsun/core/hash.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <vector>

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

uint64_t parallel_checksum64(const void* data, size_t size, uint64_t seed) {
  constexpr size_t kChunk = size_t(4) << 20;
  const size_t chunks = (size + kChunk - 1) / kChunk;
  std::vector<uint64_t> sums(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    const size_t begin = c * kChunk, n = std::min(kChunk, size - begin);
    sums[c] = checksum64(static_cast<const char*>(data) + begin, n, c);
  });
  return checksum64(sums.data(), sums.size() * sizeof(uint64_t), seed ^ size);
}

}  // namespace tsun
