#include "tsun/surface/surface_cache.h"

#include <fmt/format.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tsun/core/error.h"
#include "tsun/core/hash.h"
#include "tsun/output/atomic_file.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'T', 'S', 'U', 'N', 'S', 'U', 'R', 'F'};
constexpr uint32_t kVersion = 2;  // bump when the analysis or the layout changes

// The fixed-size part at the start of the file.
struct Header {
  char magic[8];
  uint32_t version;
  uint32_t lod_levels;
  uint64_t key;
  uint64_t faces;
  uint64_t points;
  uint64_t skipped_faces;
  double average_segments;
  int32_t smoothing_passes;
  float lod_min_x, lod_min_z, lod_size;
};

template <typename T>
size_t bytes_of(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

// Without $TSUN_CACHE_DIR or $HOME the cache goes to the temporary folder, which every user
// shares: one folder per user, made 0700, and refused if someone else made it first (or made it
// a link, or opened it to others), since a cache planted there would be read.
fs::path private_temp_folder() {
  const fs::path folder = fs::temp_directory_path() / fmt::format("tsun-cache-{}", ::geteuid());
  if (::mkdir(folder.c_str(), 0700) != 0 && errno != EEXIST)
    throw Failure(
        fmt::format("{}: cannot make the cache folder: {}", folder.string(), std::strerror(errno)));
  struct stat st {};
  if (::lstat(folder.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid() ||
      (st.st_mode & 077) != 0)
    throw Failure(
        fmt::format("{}: the cache folder is not a private folder of this user (a link, "
                    "another user's, or open to others); remove it or set "
                    "TSUN_CACHE_DIR",
                    folder.string()));
  return folder;
}

// Every field of a cache whose checksum matched, against the mesh and itself: the checksum
// only shows the file is whole, not that whoever wrote it wrote sense. "" when it is sound.
std::string unsound_because(const SurfaceAnalysis& a, uint64_t F, uint64_t P) {
  if (a.start.front() != 0) return "the first streamline does not start at point 0";
  for (size_t s = 0; s < F; ++s)
    if (a.start[s + 1] < a.start[s] || a.start[s] >= P)
      return fmt::format("streamline {} starts outside its points", s);
  if (a.start.back() != P) return "streamline offsets run past the points";
  if (a.lod_levels < 0 || a.lod_levels > 12) return "its level-of-detail depth is out of range";
  if (!std::isfinite(a.lod_min.x) || !std::isfinite(a.lod_min.y) || !(a.lod_size > 0) ||
      !std::isfinite(a.lod_size))
    return "its level-of-detail grid is not finite";
  if (!std::isfinite(a.average_segments) || a.average_segments < 0 || a.smoothing_passes < 0 ||
      a.skipped_faces > F)
    return "its summary figures are out of range";
  for (size_t f = 0; f < F; ++f) {
    if (a.level[f] > a.lod_levels) return fmt::format("face {} has a level past the tree", f);
    if (a.ridge[f] > 1) return fmt::format("face {} has a ridge flag that is not 0 or 1", f);
    const V3f& t = a.field[f];
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.z))
      return fmt::format("face {} has a non-finite direction", f);
  }
  for (const V3f& p : a.points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "a streamline point is not finite";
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
  if (!given.empty()) return given;
  fs::path folder;
  if (const char* dir = std::getenv("TSUN_CACHE_DIR"); dir && *dir)
    folder = dir;
  else if (const char* home = std::getenv("HOME"); home && *home)
    folder = fs::path(home) / ".cache" / "tsun";
  else
    folder = private_temp_folder();
  return (folder / fmt::format("surface-{:016x}.tsurf", key)).string();
}

void write_surface_cache(const std::string& path, uint64_t key, const SurfaceAnalysis& a) {
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty()) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
      throw Failure(
          fmt::format("{}: cannot make the cache folder: {}", folder.string(), ec.message()));
  }
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kVersion;
  h.lod_levels = uint32_t(a.lod_levels);
  h.key = key;
  h.faces = a.field.size();
  h.points = a.points.size();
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
    put(a.start.data(), bytes_of(a.start));
    put(a.crossed.data(), bytes_of(a.crossed));
    put(a.level.data(), bytes_of(a.level));
    put(a.points.data(), bytes_of(a.points));
    out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
    if (!out) throw Failure(fmt::format("{}: cannot write the surface cache", path));
  });
}

CacheRead read_surface_cache(const std::string& path, uint64_t key, size_t faces) {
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
  const uint64_t F = h.faces, P = h.points;
  if (faces != kAnyFaceCount && F != faces)
    return corrupt(fmt::format("made for {} faces, the terrain has {}", F, faces));
  const uint64_t expect =
      sizeof h + F * (sizeof(V3f) + 4 + 1 + 4 + 4 + 1) + 4 + P * sizeof(V3f) + sizeof(uint64_t);
  if (F > (uint64_t(1) << 34) || P > (uint64_t(1) << 36) || size != expect)
    return corrupt(fmt::format("{} bytes where its header promises {}", size, expect));
  SurfaceAnalysis& a = r.analysis;
  a.field.resize(F), a.crossings.resize(F), a.ridge.resize(F), a.start.resize(F + 1);
  a.crossed.resize(F), a.level.resize(F), a.points.resize(P);
  uint64_t sum = checksum64(&h, sizeof h);
  auto get = [&](void* data, size_t bytes) {
    in.read(static_cast<char*>(data), std::streamsize(bytes));
    sum = checksum64(data, bytes, sum);
  };
  get(a.field.data(), bytes_of(a.field));
  get(a.crossings.data(), bytes_of(a.crossings));
  get(a.ridge.data(), bytes_of(a.ridge));
  get(a.start.data(), bytes_of(a.start));
  get(a.crossed.data(), bytes_of(a.crossed));
  get(a.level.data(), bytes_of(a.level));
  get(a.points.data(), bytes_of(a.points));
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
  if (std::string why = unsound_because(a, F, P); !why.empty()) return corrupt(why);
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
                                        const std::string& path, const Log& log) {
  const uint64_t key = surface_cache_key(mesh, params);
  CacheRead r = read_surface_cache(path, key, mesh.triangles.size());
  if (r.state == CacheState::Valid) {
    log.info(fmt::format("surface analysis from {}", path));
    return std::move(r.analysis);
  }
  if (r.state == CacheState::Stale)
    log.warning(fmt::format("surface cache {} is stale ({}); rebuilding it", path, r.why));
  if (r.state == CacheState::Corrupt)
    log.warning(
        fmt::format("surface cache {} is corrupt ({}); not using it, rebuilding", path, r.why));
  if (r.state == CacheState::Missing) log.info(fmt::format("analysing the surface into {}", path));
  SurfaceAnalysis a = analyse_surface(mesh, params);
  write_surface_cache(path, key, a);
  return a;
}

}  // namespace tsun
