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
      ranks_(ranks) {
  for (const std::string& n : names_) ids_.push_back(cryptomatte_id(n));
  const int layers = (ranks_ + 1) / 2;
  planes_.assign(size_t(4 * layers), Grid<float>(width, height, 0.0f));
}

void MatteImage::set(int x, int y, std::vector<std::pair<uint32_t, float>>& coverage) {
  auto larger = [](const std::pair<uint32_t, float>& a, const std::pair<uint32_t, float>& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  };
  const size_t keep = std::min(coverage.size(), size_t(ranks_));
  std::partial_sort(coverage.begin(), coverage.begin() + ptrdiff_t(keep), coverage.end(), larger);
  for (size_t r = 0; r < size_t(ranks_); ++r) {
    const bool has = r < keep && coverage[r].second > 0;
    planes_[2 * r].at(x, y) = has ? ids_[coverage[r].first] : 0.0f;
    planes_[2 * r + 1].at(x, y) = has ? coverage[r].second : 0.0f;
  }
}

std::vector<std::pair<std::string, const float*>> MatteImage::channels() const {
  static const char* kChannel[] = {"R", "G", "B", "A"};
  std::vector<std::pair<std::string, const float*>> out;
  for (size_t i = 0; i < planes_.size(); ++i)
    out.emplace_back(fmt::format("{}{:02d}.{}", type_, i / 4, kChannel[i % 4]), planes_[i].data());
  return out;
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
