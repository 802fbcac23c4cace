#include "tsun/surface/surface_cache.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tsun/core/cache_file.h"
#include "tsun/core/cache_folder.h"
#include "tsun/core/error.h"
#include "tsun/core/hash.h"
#include "tsun/output/atomic_file.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'T', 'S', 'U', 'N', 'S', 'U', 'R', 'F'};
constexpr uint32_t kVersion = 3;  // bump when the analysis or the layout changes

// The fixed-size part at the start of the file.
struct Header {
  char magic[8];
  uint32_t version;
  uint32_t lod_levels;
  uint64_t key;
  uint64_t faces;
  uint64_t vertices;
  uint64_t ring;  // one-ring entries, all vertices together
  uint64_t skipped_faces;
  double average_segments;
  int32_t smoothing_passes;
  int32_t max_segments;
  float lod_min_x, lod_min_z, lod_size;
};

// Bytes a face, a vertex and a ring entry take on disk, after the header.
constexpr uint64_t kFaceBytes = sizeof(V3f) + 4 + 1 + 4 + 4 + 1 + 3 * 4 + 1;
constexpr uint64_t kVertexBytes = 4;
constexpr uint64_t kRingBytes = 4;

template <typename T>
size_t bytes_of(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

// Every field of a cache whose checksum matched, against the mesh and itself: the checksum
// only shows the file is whole, not that whoever wrote it wrote sense. "" when it is sound.
std::string unsound_because(const SurfaceAnalysis& a, uint64_t F, uint64_t V) {
  const MeshTopology& t = a.topology;
  if (t.ring_start.front() != 0 || t.ring_start.back() != t.ring.size())
    return "its one-ring offsets do not span the ring";
  for (size_t v = 0; v < V; ++v)
    if (t.ring_start[v + 1] < t.ring_start[v])
      return fmt::format("vertex {}'s one-ring offsets go backwards", v);
  for (int32_t q : t.ring)
    if (q < 0 || uint64_t(q) >= V) return "a one-ring names a vertex past the mesh's";
  if (a.lod_levels < 0 || a.lod_levels > 12) return "its level-of-detail depth is out of range";
  if (!std::isfinite(a.lod_min.x) || !std::isfinite(a.lod_min.y) || !(a.lod_size > 0) ||
      !std::isfinite(a.lod_size))
    return "its level-of-detail grid is not finite";
  if (!std::isfinite(a.average_segments) || a.average_segments < 0 || a.smoothing_passes < 0 ||
      a.skipped_faces > F || a.max_segments < 1 || a.max_segments > 100000)
    return "its summary figures are out of range";
  for (size_t f = 0; f < F; ++f) {
    if (a.level[f] > a.lod_levels) return fmt::format("face {} has a level past the tree", f);
    if (a.ridge[f] > 1 || t.face_ok[f] > 1)
      return fmt::format("face {} has a flag that is not 0 or 1", f);
    for (int32_t g : t.across[f])
      if (g < -1 || (g >= 0 && uint64_t(g) >= F))
        return fmt::format("face {} has a neighbour past the mesh's faces", f);
    // A streamline has its seed and at most two points a face it crosses.
    if (a.point_count[f] < 1 || a.crossed[f] > uint32_t(a.max_segments) + 1 ||
        a.point_count[f] > 2 * (uint64_t(a.max_segments) + 1))
      return fmt::format("streamline {} has more points or faces than its analysis allows", f);
    const V3f& d = a.field[f];
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
      return fmt::format("face {} has a non-finite direction", f);
  }
  return {};
}

}  // namespace

uint64_t surface_cache_key(const TriangleMesh& mesh, const SurfaceParams& p) {
  uint64_t h = checksum64(mesh.positions.data(), bytes_of(mesh.positions), kVersion);
  h = checksum64(mesh.triangles.data(), bytes_of(mesh.triangles), h);
  const std::string params = fmt::format("alpha={} smoothing={} max_segments={} ridge={}", p.alpha,
                                         p.smoothing, p.max_segments, p.ridge_threshold);
  return checksum64(params.data(), params.size(), h);
}

std::string surface_cache_path(const std::string& given, uint64_t key) {
  const std::string name = fmt::format("surface-{:016x}.tsurf", key);
  std::error_code ec;
  if (!given.empty() && fs::is_directory(given, ec)) return (fs::path(given) / name).string();
  if (!given.empty()) return given;
  return (fs::path(default_cache_folder()) / name).string();
}

void write_surface_cache(const std::string& path, uint64_t key, const SurfaceAnalysis& a) {
  make_cache_folder_for(path);
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kVersion;
  h.lod_levels = uint32_t(a.lod_levels);
  h.key = key;
  h.faces = a.field.size();
  h.vertices = a.topology.ring_start.empty() ? 0 : a.topology.ring_start.size() - 1;
  h.ring = a.topology.ring.size();
  h.max_segments = a.max_segments;
  h.skipped_faces = a.skipped_faces;
  h.average_segments = a.average_segments;
  h.smoothing_passes = a.smoothing_passes;
  h.lod_min_x = a.lod_min.x, h.lod_min_z = a.lod_min.y, h.lod_size = a.lod_size;
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    uint64_t sum = checksum64(&h, sizeof h);
    auto put = [&](const void* data, size_t size) {
      out.write(static_cast<const char*>(data), std::streamsize(size));
      sum = checksum64(data, size, sum);
    };
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    put(a.field.data(), bytes_of(a.field));
    put(a.crossings.data(), bytes_of(a.crossings));
    put(a.ridge.data(), bytes_of(a.ridge));
    put(a.point_count.data(), bytes_of(a.point_count));
    put(a.crossed.data(), bytes_of(a.crossed));
    put(a.level.data(), bytes_of(a.level));
    put(a.topology.across.data(), bytes_of(a.topology.across));
    put(a.topology.face_ok.data(), bytes_of(a.topology.face_ok));
    put(a.topology.ring_start.data(), bytes_of(a.topology.ring_start));
    put(a.topology.ring.data(), bytes_of(a.topology.ring));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    if (!out) throw Failure(fmt::format("{}: cannot write the surface cache", path));
  });
}

CacheRead read_surface_cache(const std::string& path, uint64_t key, size_t faces, size_t vertices) {
  CacheRead r;
  std::error_code ec;
  if (!fs::exists(path, ec)) return r;
  std::ifstream in(path, std::ios::binary);
  const uintmax_t size = fs::file_size(path, ec);
  Header h{};
  auto corrupt = [&](std::string why) {
    r = CacheRead{CacheState::Corrupt, std::move(why), {}};
    return r;
  };
  if (!in || ec || size < sizeof h || !in.read(reinterpret_cast<char*>(&h), sizeof h))
    return corrupt("shorter than its header");
  if (std::memcmp(h.magic, kMagic, 8) != 0) return corrupt("not a tsun surface cache");
  if (h.version != kVersion) {
    r.state = CacheState::Stale;
    r.why = fmt::format("made by cache format {}, this tsun writes {}", h.version, kVersion);
    return r;
  }
  if (h.key != key) {
    r.state = CacheState::Stale;
    r.why = "made for another terrain or other analysis parameters";
    return r;
  }
  const uint64_t F = h.faces, V = h.vertices, R = h.ring;
  if (faces != kAnyFaceCount && F != faces)
    return corrupt(fmt::format("made for {} faces, the terrain has {}", F, faces));
  if (vertices != kAnyFaceCount && V != vertices)
    return corrupt(fmt::format("made for {} vertices, the terrain has {}", V, vertices));
  const uint64_t limit = uint64_t(1) << 34;
  if (F > limit || V > limit || R > limit)
    return corrupt("its header promises more than any terrain holds");
  const uint64_t expect =
      sizeof h + F * kFaceBytes + (V + 1) * kVertexBytes + R * kRingBytes + sizeof(uint64_t);
  if (size != expect)
    return corrupt(fmt::format("{} bytes where its header promises {}", size, expect));
  SurfaceAnalysis& a = r.analysis;
  MeshTopology& t = a.topology;
  a.field.resize(F), a.crossings.resize(F), a.ridge.resize(F), a.point_count.resize(F);
  a.crossed.resize(F), a.level.resize(F);
  t.across.resize(F), t.face_ok.resize(F), t.ring_start.resize(V + 1), t.ring.resize(R);
  uint64_t sum = checksum64(&h, sizeof h);
  auto get = [&](void* data, size_t bytes) {
    in.read(static_cast<char*>(data), std::streamsize(bytes));
    sum = checksum64(data, bytes, sum);
  };
  get(a.field.data(), bytes_of(a.field));
  get(a.crossings.data(), bytes_of(a.crossings));
  get(a.ridge.data(), bytes_of(a.ridge));
  get(a.point_count.data(), bytes_of(a.point_count));
  get(a.crossed.data(), bytes_of(a.crossed));
  get(a.level.data(), bytes_of(a.level));
  get(t.across.data(), bytes_of(t.across));
  get(t.face_ok.data(), bytes_of(t.face_ok));
  get(t.ring_start.data(), bytes_of(t.ring_start));
  get(t.ring.data(), bytes_of(t.ring));
  uint64_t stored = 0;
  in.read(reinterpret_cast<char*>(&stored), sizeof stored);
  if (!in) return corrupt("truncated");
  if (stored != sum) return corrupt("its checksum does not match its contents");
  a.lod_levels = h.lod_levels > 64 ? -1 : int(h.lod_levels);
  a.lod_min = V2f(h.lod_min_x, h.lod_min_z);
  a.lod_size = h.lod_size;
  a.average_segments = h.average_segments;
  a.smoothing_passes = h.smoothing_passes;
  a.skipped_faces = size_t(h.skipped_faces);
  t.skipped_faces = a.skipped_faces;
  a.max_segments = h.max_segments;
  if (std::string why = unsound_because(a, F, V); !why.empty()) return corrupt(why);
  r.state = CacheState::Valid;
  return r;
}

uint64_t surface_cache_file_key(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  Header h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h) || std::memcmp(h.magic, kMagic, 8) != 0)
    return 0;
  return h.key;
}

SurfaceAnalysis cached_surface_analysis(const TriangleMesh& mesh, const SurfaceParams& params,
                                        const std::string& path, const Log& log,
                                        const AnalysisProgress& progress) {
  const uint64_t key = surface_cache_key(mesh, params);
  CacheRead r = read_surface_cache(path, key, mesh.triangles.size(), mesh.positions.size());
  if (r.state == CacheState::Valid) {
    log.info(fmt::format("surface analysis from {}", path));
    prepare_tracing(r.analysis, mesh);
    return std::move(r.analysis);
  }
  if (r.state == CacheState::Stale)
    log.warning(fmt::format("surface cache {} is stale ({}); rebuilding it", path, r.why));
  if (r.state == CacheState::Corrupt)
    log.warning(
        fmt::format("surface cache {} is corrupt ({}); not using it, rebuilding", path, r.why));
  if (r.state == CacheState::Missing) log.info(fmt::format("analysing the surface into {}", path));
  SurfaceAnalysis a = analyse_surface(mesh, params, progress);
  write_surface_cache(path, key, a);
  return a;
}

}  // namespace tsun
