// ESRI ASCII grids (.asc): a header of ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter,
// cellsize and optionally NODATA_value, then nrows lines of ncols heights, north first.
// The grid is placed with its north-west sample at the origin, like a height map; the file's
// corner coordinates are kept out of the mesh so float precision stays in the terrain.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tsun/scene/scene.h"
#include "tsun/terrain/height_grid.h"
#include "tsun/terrain/readers.h"

namespace tsun {
namespace {

// Splits a text file into whitespace-separated words, remembering where each one starts.
class Words {
 public:
  explicit Words(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InputError({path, 0, 0}, "cannot open ESRI ASCII grid");
  }
  bool next(std::string& word, SourceLocation& at) {
    while (true) {
      while (pos_ < line_.size() && std::isspace(static_cast<unsigned char>(line_[pos_]))) ++pos_;
      if (pos_ < line_.size()) break;
      if (!std::getline(in_, line_)) return false;
      ++line_no_;
      pos_ = 0;
    }
    size_t start = pos_;
    while (pos_ < line_.size() && !std::isspace(static_cast<unsigned char>(line_[pos_]))) ++pos_;
    word = line_.substr(start, pos_ - start);
    at = {path_, line_no_, int(start) + 1};
    return true;
  }
  SourceLocation end() const { return {path_, line_no_, int(line_.size()) + 1}; }

 private:
  std::string path_;
  std::ifstream in_;
  std::string line_;
  size_t pos_ = 0;
  int line_no_ = 0;
};

double to_number(const std::string& w, const SourceLocation& at, const char* what) {
  double v = 0;
  auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || ptr != w.data() + w.size())
    throw InputError(at, fmt::format("expected {}, got '{}'", what, w));
  return v;
}

}  // namespace

TerrainData read_ascii_grid(const TerrainSettings& t, const Log& log) {
  Words words(t.source);
  std::map<std::string, double> header;
  std::string w;
  SourceLocation at;
  bool have_word = false;
  // Header lines are "key value"; the first word that is a number starts the data.
  while ((have_word = words.next(w, at))) {
    if (!w.empty() && (std::isdigit(static_cast<unsigned char>(w[0])) || w[0] == '-' ||
                       w[0] == '+' || w[0] == '.'))
      break;
    std::string key = w;
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    std::string value;
    SourceLocation value_at;
    if (!words.next(value, value_at))
      throw InputError(words.end(), fmt::format("'{}' has no value", w));
    static const char* known[] = {"ncols",     "nrows",     "xllcorner", "xllcenter",
                                  "yllcorner", "yllcenter", "cellsize",  "nodata_value"};
    if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return key == k; }) ==
        std::end(known))
      throw InputError(at, fmt::format("unknown ESRI ASCII grid header key '{}'", w));
    header[key] = to_number(value, value_at, "a number");
  }
  for (const char* required : {"ncols", "nrows", "cellsize"})
    if (!header.count(required))
      throw InputError({t.source, 1, 1}, fmt::format("the header has no '{}'", required));
  double ncols = header["ncols"], nrows = header["nrows"];
  if (ncols < 2 || nrows < 2 || ncols != std::floor(ncols) || nrows != std::floor(nrows) ||
      ncols * nrows > 4e8)
    throw InputError(
        {t.source, 1, 1},
        fmt::format("ncols {} x nrows {} is not a usable grid (at least 2x2)", ncols, nrows));
  // A cell wider than 1000 km is no terrain; 1e30 would overflow the normals' float products.
  if (!(header["cellsize"] > 0 && header["cellsize"] <= 1e6))
    throw InputError(
        {t.source, 0, 0},
        fmt::format("cellsize {} must be positive and at most 1e6 (metres)", header["cellsize"]));

  check_grid_budget({t.source, 1, 1}, long(ncols), long(nrows), t.max_memory_mb);
  HeightGrid grid{int(ncols), int(nrows), {}};
  // Reserved from what the file can hold (each value takes two bytes at least), not from the
  // header alone: a 100-byte file promising 20000 x 20000 values must not allocate 1.6 GB.
  const size_t expected = size_t(ncols * nrows);
  std::error_code size_ec;
  const uintmax_t file_bytes = std::filesystem::file_size(t.source, size_ec);
  if (!size_ec && double(expected) * 2 > double(file_bytes) + 2)
    throw InputError({t.source, 1, 1},
                     fmt::format("the header promises {} x {} = {} values, more than the file's {} "
                                 "bytes can hold",
                                 ncols, nrows, expected, file_bytes));
  grid.heights.reserve(expected);
  std::optional<double> nodata;
  if (header.count("nodata_value")) nodata = header["nodata_value"];
  if (t.nodata) nodata = t.nodata;
  for (; have_word; have_word = words.next(w, at)) {
    if (grid.heights.size() == expected)
      throw InputError(at,
                       fmt::format("more values than the header's ncols x nrows = {}", expected));
    double v = to_number(w, at, "a height");
    const bool missing = nodata && v == *nodata;
    if (!missing && !(std::fabs(v * t.height_scale) < 1e9))
      throw InputError(at, fmt::format("height '{}' is not a finite height below 1e9 metres", w));
    grid.heights.push_back(missing ? NAN : float(v * t.height_scale));
  }
  if (grid.heights.size() != size_t(ncols * nrows))
    throw InputError(words.end(),
                     fmt::format("the data ends after {} values; the header's ncols x nrows is {}",
                                 grid.heights.size(), size_t(ncols * nrows)));
  TerrainData d;
  d.format = "ESRI ASCII grid";
  d.grid_columns = grid.columns;
  d.grid_rows = grid.rows;
  d.cell_size = header["cellsize"];
  if (t.cell_size && *t.cell_size != d.cell_size) {
    log.warning(fmt::format("{}: terrain.cell_size {} replaces the file's cellsize {}", t.source,
                            *t.cell_size, d.cell_size));
    d.cell_size = *t.cell_size;
  }
  d.mesh = grid_to_mesh(grid, d.cell_size, &d.nodata_samples);
  return d;
}

}  // namespace tsun
