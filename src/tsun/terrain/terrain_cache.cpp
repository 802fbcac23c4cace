#include "tsun/terrain/terrain_cache.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

#include "tsun/core/cache_file.h"
#include "tsun/core/hash.h"
#include "tsun/core/path.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/subdivision.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'T', 'S', 'U', 'N', 'M', 'E', 'S', 'H'};
constexpr uint32_t kVersion = 1;  // bump when the layout or a reader's result changes

struct Header {
  char magic[8];
  uint32_t version;
  int32_t grid_columns, grid_rows;
  int32_t pad;
  uint64_t key;
  uint64_t positions, triangles, edges;   // counts
  uint64_t format_bytes, warnings_bytes;  // the texts after the header
  uint64_t nodata_samples, degenerate_faces_removed;
  double cell_size;
  float bounds[6];  // min, max
  uint64_t sum;     // of everything after the header, block by block (body_sum)
};

template <typename V>
size_t bytes_of(const V& v) {
  return v.size() * sizeof(v[0]);
}

// The blocks after the header, in file order: the reader's format and the warnings as text,
// then the mesh's arrays and its edges. Byte is char to fill them, const char to write them.
template <typename Byte, typename Text, typename Mesh, typename Edges>
std::vector<std::pair<Byte*, size_t>> body_blocks(Text& format, Text& warnings, Mesh& m,
                                                  Edges& edges) {
  auto block = [](auto& v) {
    return std::pair<Byte*, size_t>{reinterpret_cast<Byte*>(v.data()), bytes_of(v)};
  };
  return {block(format),         block(warnings),         block(m.positions), block(m.triangles),
          block(m.face_normals), block(m.vertex_normals), block(edges)};
}

template <typename Byte>
uint64_t body_sum(const std::vector<std::pair<Byte*, size_t>>& blocks) {
  uint64_t h = kVersion;
  for (const auto& [data, bytes] : blocks) h = parallel_checksum64(data, bytes, h);
  return h;
}

// The source file's bytes, read a piece at a time on every thread; nothing when it cannot be
// read.
std::optional<uint64_t> file_sum(const std::string& path) {
  const CacheFileReader in(path);
  if (!in.open() || in.size() < 0) return std::nullopt;
  return parallel_checksum64(size_t(in.size()), 0, [&](size_t begin, size_t n, char* into) {
    return in.read_at(into, n, off_t(begin)) == n;
  });
}

// The mesh this build makes of a small uneven grid at the settings' refinement: it changes when
// the way terrains are refined, triangulated or given edges does.
uint64_t recipe_fingerprint(const TerrainSettings& settings) {
  PolygonMesh grid;
  constexpr int kN = 4;
  for (int z = 0; z <= kN; ++z)
    for (int x = 0; x <= kN; ++x)
      grid.positions.push_back(V3f(float(x), float((x * 7 + z * 3) % 5) * 0.4f, float(z)));
  for (int z = 0; z < kN; ++z)
    for (int x = 0; x < kN; ++x) {
      const int a = z * (kN + 1) + x, b = a + kN + 1;
      if (settings.subdivision_scheme == SubdivisionScheme::Loop) {  // Loop takes triangles
        grid.face_sizes.insert(grid.face_sizes.end(), {3, 3});
        grid.face_indices.insert(grid.face_indices.end(), {a, b, b + 1, a, b + 1, a + 1});
      } else {
        grid.face_sizes.push_back(4);
        grid.face_indices.insert(grid.face_indices.end(), {a, b, b + 1, a + 1});
      }
    }
  TerrainSettings small;
  small.subdivision_level = settings.subdivision_level;
  small.subdivision_scheme = settings.subdivision_scheme;
  const TriangleMesh m = triangulate(subdivide(std::move(grid), small));
  const MeshEdges edges = build_edges(m);
  uint64_t h = checksum64(m.positions.data(), bytes_of(m.positions), kVersion);
  h = checksum64(m.triangles.data(), bytes_of(m.triangles), h);
  h = checksum64(m.face_normals.data(), bytes_of(m.face_normals), h);
  h = checksum64(m.vertex_normals.data(), bytes_of(m.vertex_normals), h);
  return checksum64(edges.data(), bytes_of(edges), h);
}

}  // namespace

std::optional<uint64_t> terrain_cache_key(const TerrainSettings& settings) {
  const std::optional<uint64_t> source = file_sum(settings.source);
  if (!source) return std::nullopt;
  // Every setting that shapes the mesh, as text (the extension picks the reader).
  const std::string text = fmt::format(
      "{}|{}|{}|{}|{}|{}|{}|{}|{}|{}", lower_extension(settings.source),
      settings.cell_size ? fmt::format("{}", *settings.cell_size) : "file", settings.height_scale,
      int(settings.up), settings.nodata ? fmt::format("{}", *settings.nodata) : "none",
      settings.subdivision_level, int(settings.subdivision_scheme),
      settings.subdivision_max_memory_mb, settings.max_memory_mb, recipe_fingerprint(settings));
  return checksum64(text.data(), text.size(), *source ^ kVersion);
}

std::string terrain_cache_path(const std::string& folder, uint64_t key) {
  return (fs::path(folder) / fmt::format("terrain-{:016x}.tmesh", key)).string();
}

TerrainCacheRead read_terrain_cache(const std::string& path, uint64_t key) {
  TerrainCacheRead r;
  auto corrupt = [&](std::string why) {
    r.state = CacheState::Corrupt;
    r.why = std::move(why);
    return std::move(r);
  };
  const CacheFileReader in(path);
  Header h{};
  if (CacheHeaderCheck c = check_cache_header(in, h, kMagic, "terrain cache", kVersion, key,
                                              "made for another terrain or settings");
      c.state != CacheState::Valid) {
    r.state = c.state, r.why = std::move(c.why);
    return r;
  }
  // Counts a 24 GiB machine could hold, so the sizes below cannot overflow.
  constexpr uint64_t kMaxCount = uint64_t(1) << 31, kMaxText = uint64_t(1) << 20;
  if (h.positions == 0 || h.positions > kMaxCount || h.triangles == 0 || h.triangles > kMaxCount ||
      h.edges > 3 * h.triangles || h.format_bytes > kMaxText || h.warnings_bytes > kMaxText)
    return corrupt(fmt::format("its header says {} vertices, {} triangles and {} edges",
                               h.positions, h.triangles, h.edges));
  Terrain t;
  TriangleMesh& m = t.mesh;
  std::string format(h.format_bytes, '\0'), warnings(h.warnings_bytes, '\0');
  m.positions.resize(h.positions);
  m.triangles.resize(h.triangles);
  m.face_normals.resize(h.triangles);
  m.vertex_normals.resize(h.positions);
  t.edges.resize(h.edges);
  const auto blocks = body_blocks<char>(format, warnings, m, t.edges);
  uint64_t expect = sizeof h;
  for (const auto& b : blocks) expect += b.second;
  if (uint64_t(in.size()) != expect)
    return corrupt(fmt::format("{} bytes where its header promises {}", in.size(), expect));
  // In 4 MiB pieces on every thread: the fresh pages' faults are most of the read.
  struct Piece {
    char* data;
    size_t bytes;
    off_t offset;
  };
  std::vector<Piece> pieces;
  off_t offset = sizeof h;
  for (const auto& [data, bytes] : blocks) {
    for (size_t done = 0; done < bytes; done += size_t(4) << 20)
      pieces.push_back(
          {data + done, std::min(size_t(4) << 20, bytes - done), offset + off_t(done)});
    offset += off_t(bytes);
  }
  std::vector<uint8_t> whole(pieces.size(), 0);
  tbb::parallel_for(size_t(0), pieces.size(), [&](size_t i) {
    whole[i] = in.read_at(pieces[i].data, pieces[i].bytes, pieces[i].offset) == pieces[i].bytes;
  });
  if (std::find(whole.begin(), whole.end(), 0) != whole.end()) return corrupt("truncated");
  if (body_sum(blocks) != h.sum) return corrupt("its checksum does not match its contents");
  // What a checksum cannot vouch for: every index in range, a real box.
  const int n = int(h.positions);
  std::vector<uint8_t> bad(size_t(h.triangles + h.edges + 63) / 64, 0);
  tbb::parallel_for(size_t(0), bad.size(), [&](size_t c) {
    for (size_t i = c * 64; i < std::min<size_t>((c + 1) * 64, h.triangles + h.edges); ++i) {
      if (i < h.triangles) {
        for (int v : m.triangles[i]) bad[c] |= v < 0 || v >= n;
      } else {
        const MeshEdge& e = t.edges[i - h.triangles];
        bad[c] |= e.v0 < 0 || e.v1 >= n || e.v0 >= e.v1 || e.f0 < 0 || e.f0 >= int(h.triangles) ||
                  e.f1 < -1 || e.f1 >= int(h.triangles);
      }
    }
  });
  if (std::find(bad.begin(), bad.end(), 1) != bad.end())
    return corrupt("it names a vertex or face that is not there");
  for (float b : h.bounds)
    if (!std::isfinite(b)) return corrupt("its bounds are not finite");
  m.bounds =
      Box3f(V3f(h.bounds[0], h.bounds[1], h.bounds[2]), V3f(h.bounds[3], h.bounds[4], h.bounds[5]));
  t.source.format = std::move(format);
  t.source.grid_columns = h.grid_columns;
  t.source.grid_rows = h.grid_rows;
  t.source.cell_size = h.cell_size;
  t.source.nodata_samples = h.nodata_samples;
  t.source.degenerate_faces_removed = h.degenerate_faces_removed;
  for (size_t at = 0; at < warnings.size();) {
    const size_t end = std::min(warnings.find('\n', at), warnings.size());
    r.warnings.push_back(warnings.substr(at, end - at));
    at = end + 1;
  }
  t.from_cache = true;
  r.terrain = std::move(t);
  r.state = CacheState::Valid;
  return r;
}

uint64_t terrain_cache_file_key(const std::string& path) {
  const CacheFileReader in(path);
  Header h{};
  if (!in.open() || !read_cache_header(in, &h, sizeof h, kMagic, "terrain cache").empty()) return 0;
  return h.key;
}

void write_terrain_cache(const std::string& path, uint64_t key, const Terrain& terrain,
                         const std::vector<std::string>& warnings) {
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kVersion, h.key = key;
  const TriangleMesh& m = terrain.mesh;
  h.positions = m.positions.size(), h.triangles = m.triangles.size(),
  h.edges = terrain.edges.size();
  h.grid_columns = terrain.source.grid_columns, h.grid_rows = terrain.source.grid_rows;
  h.cell_size = terrain.source.cell_size;
  h.nodata_samples = terrain.source.nodata_samples;
  h.degenerate_faces_removed = terrain.source.degenerate_faces_removed;
  const float bounds[6] = {m.bounds.min.x, m.bounds.min.y, m.bounds.min.z,
                           m.bounds.max.x, m.bounds.max.y, m.bounds.max.z};
  std::memcpy(h.bounds, bounds, sizeof bounds);
  std::string text;
  for (const std::string& w : warnings) text += (text.empty() ? "" : "\n") + w;
  const auto blocks =
      body_blocks<const char>(terrain.source.format, std::as_const(text), m, terrain.edges);
  h.format_bytes = terrain.source.format.size(), h.warnings_bytes = text.size();
  h.sum = body_sum(blocks);
  std::vector<std::pair<const void*, size_t>> file{{&h, sizeof h}};
  for (const auto& b : blocks) file.emplace_back(b.first, b.second);
  write_cache_file(path, "the terrain cache", file);
}

Terrain cached_terrain(const TerrainReaderRegistry& readers, const TerrainSettings& settings,
                       const std::string& folder, const Log& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::optional<uint64_t> key = folder.empty() || !readers.handles(settings.source)
                                          ? std::nullopt
                                          : terrain_cache_key(settings);
  if (!key) return load_terrain(readers, settings, log);  // it says what is wrong, if anything
  const std::string path = terrain_cache_path(folder, *key);
  TerrainCacheRead r = read_terrain_cache(path, *key);
  say_cache_state(log, "terrain", path, r.state, r.why);
  if (r.state == CacheState::Valid) {
    for (const std::string& w : r.warnings) log.warning(w);
    r.terrain->seconds.read =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(*r.terrain);
  }
  // Loaded with its warnings kept, to be said again by every process that reads the cache.
  std::vector<std::string> warnings;
  const Log keeping([&](Log::Level level, const std::string& message) {
    if (level == Log::Level::Warning) {
      warnings.push_back(message);
      log.warning(message);
    } else {
      log.info(message);
    }
  });
  Terrain t = load_terrain(readers, settings, keeping);
  keep_in_cache(log, "terrain", [&] { write_terrain_cache(path, *key, t, warnings); });
  return t;
}

}  // namespace tsun
