// Cryptomatte (Psyop's specification 1.2.0): named, anti-aliased mattes a compositor keys by
// name in Nuke, Blender, Fusion or Houdini. Per matte type ("CryptoStyle"), ranks of (id,
// coverage) pairs, the largest coverage first, in layers NAME00, NAME01, ... (.R .G .B .A: id,
// coverage, id, coverage), and in the header the type's name, hash, conversion and manifest
// (JSON, name to the hex of its id).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tsun {

// MurmurHash3_x86_32 of the bytes (UTF-8 for names), as the specification requires.
uint32_t murmur3_32(std::string_view bytes, uint32_t seed = 0);

// A name's id as the pixels hold it: the hash's bits as a float, its exponent moved off 0 and
// 255 (no denormals, zeros, infinities or NaNs).
float cryptomatte_id(std::string_view name);
// The manifest's spelling of an id: the float's bits, 8 lower-case hex digits.
std::string cryptomatte_hex(float id);

// One matte type's pixels: for each pixel up to `ranks` (name index, coverage) pairs, kept
// compact (most pixels hold one or two) and laid out as the EXR's channels only when written.
class MatteImage {
 public:
  MatteImage(std::string type_name, std::vector<std::string> names, int width, int height,
             int ranks = 6);

  const std::string& type_name() const { return type_; }
  const std::vector<std::string>& names() const { return names_; }
  int ranks() const { return ranks_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // A pixel's (name index, coverage) pairs, in any order.
  using Coverage = std::vector<std::pair<uint32_t, float>>;

  // Sets row y from coverage_at(x, pairs), called for x = 0 .. width - 1 with `pairs` empty:
  // the `ranks` largest of a pixel are kept, largest first (ties: the lower index first, so it
  // is deterministic); zero coverages are dropped. Rows may be set from several threads at once,
  // one row by one thread. A row is stored once, at its size: grown pixel by pixel, its entries
  // were copied as they outgrew their space, and the copies faulted in fresh pages.
  template <typename CoverageAt>
  void set_row(int y, CoverageAt&& coverage_at) {
    std::vector<uint8_t> count(static_cast<size_t>(width_));
    std::vector<Entry> entries;
    entries.reserve(2 * size_t(width_));  // most pixels hold one or two
    Coverage pairs;
    for (int x = 0; x < width_; ++x) {
      pairs.clear();
      coverage_at(x, pairs);
      count[size_t(x)] = keep_largest(pairs, entries);
    }
    store_row(y, std::move(count), entries);
  }

  // The EXR channels' names, NAME00.R ... in rank order (ranks / 2 layers, rounded up), and
  // their values for rows [y0, y1): pixel (x, y)'s first at out[((y - y0) * width + x) * stride].
  std::vector<std::string> channel_names() const;
  void fill(int y0, int y1, float* out, size_t stride) const;
  // The header's key (the first 7 hex digits of the type name's hash) and its four entries.
  std::string key() const;
  std::string manifest() const;  // {"name":"hex",...}, names sorted

 private:
  struct Entry {
    uint32_t name;
    float coverage;
  };
  struct Row {                   // empty where no pixel of the row has a name
    std::vector<uint8_t> count;  // per pixel, how many entries (a pixel's follow the last's)
    std::vector<Entry> entries;
  };
  // Appends the `ranks` largest of `pairs` to `into`, largest first; returns how many.
  uint8_t keep_largest(Coverage& pairs, std::vector<Entry>& into) const;
  void store_row(int y, std::vector<uint8_t> count, const std::vector<Entry>& entries);
  size_t channel_count() const { return size_t(4 * ((ranks_ + 1) / 2)); }  // whole layers

  std::string type_;
  std::vector<std::string> names_;
  std::vector<float> ids_;  // per name
  int width_, height_, ranks_;
  std::vector<Row> rows_;
};

}  // namespace tsun
