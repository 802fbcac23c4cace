#include "tsun/output/cryptomatte.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <map>

namespace tsun {

namespace {
uint32_t rotl(uint32_t x, int r) {
  return (x << r) | (x >> (32 - r));
}
}  // namespace

// Austin Appleby's MurmurHash3_x86_32: 4-byte little-endian blocks, then the tail, then the
// finaliser.
uint32_t murmur3_32(std::string_view bytes, uint32_t seed) {
  const uint32_t c1 = 0xcc9e2d51, c2 = 0x1b873593;
  const size_t n = bytes.size(), blocks = n / 4;
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  uint32_t h = seed;
  for (size_t i = 0; i < blocks; ++i) {
    uint32_t k = uint32_t(p[4 * i]) | uint32_t(p[4 * i + 1]) << 8 | uint32_t(p[4 * i + 2]) << 16 |
                 uint32_t(p[4 * i + 3]) << 24;
    k *= c1;
    k = rotl(k, 15);
    k *= c2;
    h ^= k;
    h = rotl(h, 13);
    h = h * 5 + 0xe6546b64;
  }
  const unsigned char* tail = p + 4 * blocks;
  uint32_t k = 0;
  switch (n & 3) {
    case 3:
      k ^= uint32_t(tail[2]) << 16;
      [[fallthrough]];
    case 2:
      k ^= uint32_t(tail[1]) << 8;
      [[fallthrough]];
    case 1:
      k ^= uint32_t(tail[0]);
      k *= c1;
      k = rotl(k, 15);
      k *= c2;
      h ^= k;
  }
  h ^= uint32_t(n);
  h ^= h >> 16;
  h *= 0x85ebca6b;
  h ^= h >> 13;
  h *= 0xc2b2ae35;
  h ^= h >> 16;
  return h;
}

float cryptomatte_id(std::string_view name) {
  uint32_t h = murmur3_32(name);
  const uint32_t exponent = h >> 23 & 255;
  if (exponent == 0 || exponent == 255) h ^= 1u << 23;
  float f;
  std::memcpy(&f, &h, 4);
  return f;
}

std::string cryptomatte_hex(float id) {
  uint32_t bits;
  std::memcpy(&bits, &id, 4);
  return fmt::format("{:08x}", bits);
}

MatteImage::MatteImage(std::string type_name, std::vector<std::string> names, int width, int height,
                       int ranks)
    : type_(std::move(type_name)),
      names_(std::move(names)),
      width_(width),
      height_(height),
      ranks_(std::clamp(ranks, 1, 255)),  // a pixel's count of pairs is a byte
      rows_(size_t(height)) {
  for (const std::string& n : names_) ids_.push_back(cryptomatte_id(n));
}

uint8_t MatteImage::keep_largest(Coverage& pairs, std::vector<Entry>& into) const {
  auto larger = [](const std::pair<uint32_t, float>& a, const std::pair<uint32_t, float>& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  };
  const size_t keep = std::min(pairs.size(), size_t(ranks_));
  // Most pixels hold a few names: sorted by insertion, the same order partial_sort gives
  // (`larger` tells any two apart, a pixel's names being distinct).
  if (pairs.size() <= 8) {
    for (size_t i = 1; i < pairs.size(); ++i)
      for (size_t j = i; j > 0 && larger(pairs[j], pairs[j - 1]); --j)
        std::swap(pairs[j], pairs[j - 1]);
  } else {
    std::partial_sort(pairs.begin(), pairs.begin() + ptrdiff_t(keep), pairs.end(), larger);
  }
  uint8_t n = 0;
  for (size_t r = 0; r < keep; ++r)
    if (pairs[r].second > 0) into.push_back({pairs[r].first, pairs[r].second}), ++n;
  return n;
}

void MatteImage::store_row(int y, std::vector<uint8_t> count, const std::vector<Entry>& entries) {
  Row& row = rows_[size_t(y)];
  if (entries.empty()) {
    row = Row{};
    return;
  }
  row.count = std::move(count);
  row.entries.assign(entries.begin(), entries.end());
}

std::vector<std::string> MatteImage::channel_names() const {
  static const char* kChannel[] = {"R", "G", "B", "A"};
  std::vector<std::string> out;
  for (size_t i = 0; i < channel_count(); ++i)
    out.push_back(fmt::format("{}{:02d}.{}", type_, i / 4, kChannel[i % 4]));
  return out;
}

void MatteImage::fill(int y0, int y1, float* out, size_t stride) const {
  const size_t channels = channel_count();
  for (int y = y0; y < y1; ++y) {
    const Row& row = rows_[size_t(y)];
    const Entry* e = row.entries.data();
    for (int x = 0; x < width_; ++x) {
      float* p = out + (size_t(y - y0) * width_ + x) * stride;
      std::fill_n(p, channels, 0.0f);
      if (row.count.empty()) continue;
      for (uint8_t r = 0; r < row.count[size_t(x)]; ++r, ++e) {
        p[2 * r] = ids_[e->name];
        p[2 * r + 1] = e->coverage;
      }
    }
  }
}

std::string MatteImage::key() const {
  return fmt::format("{:08x}", murmur3_32(type_)).substr(0, 7);
}

std::string MatteImage::manifest() const {
  std::map<std::string, std::string> sorted;
  for (size_t i = 0; i < names_.size(); ++i) sorted[names_[i]] = cryptomatte_hex(ids_[i]);
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [name, hex] : sorted) j[name] = hex;
  return j.dump();
}

}  // namespace tsun
