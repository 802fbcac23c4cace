#include "tsun/core/hash.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <memory>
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

namespace {

// The chunks of 4 MiB on every thread, chunk c summed with seed c by `sum(c, begin, n)` (nothing
// when its bytes could not be had), then the chunks' sums in order.
template <typename SumChunk>
std::optional<uint64_t> sum_by_chunks(size_t size, uint64_t seed, const SumChunk& sum) {
  constexpr size_t kChunk = size_t(4) << 20;
  const size_t chunks = (size + kChunk - 1) / kChunk;
  std::vector<uint64_t> sums(chunks);
  std::vector<uint8_t> had(chunks, 0);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    const size_t begin = c * kChunk;
    const std::optional<uint64_t> s = sum(c, begin, std::min(kChunk, size - begin));
    had[c] = s.has_value();
    sums[c] = s.value_or(0);
  });
  if (std::find(had.begin(), had.end(), 0) != had.end()) return std::nullopt;
  return checksum64(sums.data(), sums.size() * sizeof(uint64_t), seed ^ size);
}

}  // namespace

uint64_t parallel_checksum64(const void* data, size_t size, uint64_t seed) {
  return *sum_by_chunks(size, seed, [&](size_t c, size_t begin, size_t n) {
    return std::optional<uint64_t>(checksum64(static_cast<const char*>(data) + begin, n, c));
  });
}

std::optional<uint64_t> parallel_checksum64(
    size_t size, uint64_t seed,
    const std::function<bool(size_t begin, size_t n, char* into)>& read) {
  return sum_by_chunks(size, seed, [&](size_t c, size_t begin, size_t n) {
    const std::unique_ptr<char[]> bytes(new char[n]);  // filled by the read, not zeroed first
    return read(begin, n, bytes.get()) ? std::optional<uint64_t>(checksum64(bytes.get(), n, c))
                                       : std::nullopt;
  });
}

}  // namespace tsun
