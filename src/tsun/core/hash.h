// Content hashes for naming caches and stamping outputs (FNV-1a, 64-bit: stable across
// machines and versions, which is all these hashes need; not for security).
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace tsun {

class ContentHash {
 public:
  ContentHash& add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      value_ ^= c;
      value_ *= 0x100000001b3ull;
    }
    return *this;
  }
  uint64_t value() const { return value_; }
  std::string hex() const;

 private:
  uint64_t value_ = 0xcbf29ce484222325ull;
};

// A fast checksum of a block of bytes, eight at a time (for cache files: it catches flipped
// and lost bytes; it is not a content name).
uint64_t checksum64(const void* data, size_t size, uint64_t seed = 0);

// checksum64 of a large block, 4 MiB chunks on every thread, the chunks' sums then summed in
// order: the same value on any thread count (though not checksum64's of the same bytes).
uint64_t parallel_checksum64(const void* data, size_t size, uint64_t seed = 0);

// The same sum of `size` bytes that are not in memory (a file's): `read(begin, n, into)` puts
// the n bytes at `begin` into `into` and says whether it could; nothing when a read could not.
std::optional<uint64_t> parallel_checksum64(
    size_t size, uint64_t seed,
    const std::function<bool(size_t begin, size_t n, char* into)>& read);

}  // namespace tsun
