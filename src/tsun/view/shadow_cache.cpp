#include "tsun/view/shadow_cache.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "tsun/core/cache_file.h"
#include "tsun/core/hash.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'T', 'S', 'U', 'N', 'S', 'H', 'A', 'D'};
constexpr uint32_t kVersion = 1;  // bump when the layout changes

struct Header {
  char magic[8];
  uint32_t version;
  int32_t width, height;
  int32_t pad;
  uint64_t key;
  double frame[12];  // right, up, towards, then u0, v0, cell
  uint64_t sum;      // checksum64 of the depths
};

// A small terrain whose map changes when the way maps are made does.
uint64_t recipe_fingerprint(const V3d& towards_light) {
  TriangleMesh m;
  for (int z = 0; z < 4; ++z)
    for (int x = 0; x < 4; ++x)
      m.positions.push_back(V3f(float(x), float((x * 7 + z * 3) % 5) * 0.4f, float(z)));
  for (int z = 0; z < 3; ++z)
    for (int x = 0; x < 3; ++x) {
      const int a = z * 4 + x;
      m.triangles.push_back({a, a + 4, a + 1});
      m.triangles.push_back({a + 1, a + 4, a + 5});
    }
  const ShadowMap map(m, towards_light, 24);
  const ShadowMap::Frame f = map.frame();
  uint64_t h = checksum64(&f, sizeof f, kVersion);
  return checksum64(map.depths().data(), map.depths().size() * sizeof(float), h);
}

}  // namespace

uint64_t shadow_cache_key(const TriangleMesh& mesh, const V3d& towards_light, int size) {
  uint64_t h =
      parallel_checksum64(mesh.positions.data(), mesh.positions.size() * sizeof(V3f), kVersion);
  h = parallel_checksum64(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]),
                          h);
  const double light[3] = {towards_light.x, towards_light.y, towards_light.z};
  h = checksum64(light, sizeof light, h ^ uint64_t(size));
  const uint64_t recipe = recipe_fingerprint(towards_light);
  return checksum64(&recipe, sizeof recipe, h);
}

std::string shadow_cache_path(const std::string& folder, uint64_t key) {
  return (fs::path(folder) / fmt::format("shadow-{:016x}.tshadow", key)).string();
}

ShadowCacheRead read_shadow_cache(const std::string& path, uint64_t key) {
  ShadowCacheRead r;
  auto corrupt = [&](std::string why) {
    r.state = CacheState::Corrupt;
    r.why = std::move(why);
    return std::move(r);
  };
  const CacheFileReader in(path);
  Header h{};
  if (CacheHeaderCheck c = check_cache_header(in, h, kMagic, "shadow cache", kVersion, key,
                                              "made for another terrain or light");
      c.state != CacheState::Valid) {
    r.state = c.state, r.why = std::move(c.why);
    return r;
  }
  if (h.width < 2 || h.height < 2 || h.width > 65536 || h.height > 65536)
    return corrupt(fmt::format("its header says {}x{} cells", h.width, h.height));
  const size_t cells = size_t(h.width) * size_t(h.height);
  const uint64_t expect = sizeof h + cells * sizeof(float);
  if (uint64_t(in.size()) != expect)
    return corrupt(fmt::format("{} bytes where its header promises {}", in.size(), expect));
  Grid<float> depths(h.width, h.height);
  if (in.read_at(depths.data(), cells * sizeof(float), sizeof h) != cells * sizeof(float))
    return corrupt("truncated");
  if (checksum64(depths.data(), cells * sizeof(float)) != h.sum)
    return corrupt("its checksum does not match its contents");
  const double* d = h.frame;
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(d[i])) return corrupt("its frame is not finite");
  if (!(d[11] > 0)) return corrupt("its cell size is not positive");
  const ShadowMap::Frame f{
      V3d(d[0], d[1], d[2]), V3d(d[3], d[4], d[5]), V3d(d[6], d[7], d[8]), d[9], d[10], d[11]};
  r.map = std::make_shared<const ShadowMap>(f, std::move(depths));
  r.state = CacheState::Valid;
  return r;
}

uint64_t shadow_cache_file_key(const std::string& path) {
  const CacheFileReader in(path);
  Header h{};
  if (!in.open() || !read_cache_header(in, &h, sizeof h, kMagic, "shadow cache").empty()) return 0;
  return h.key;
}

void write_shadow_cache(const std::string& path, uint64_t key, const ShadowMap& map) {
  const Grid<float>& depths = map.depths();
  const ShadowMap::Frame f = map.frame();
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kVersion, h.key = key;
  h.width = depths.width(), h.height = depths.height();
  const double frame[12] = {f.right.x,   f.right.y,   f.right.z,   f.up.x, f.up.y, f.up.z,
                            f.towards.x, f.towards.y, f.towards.z, f.u0,   f.v0,   f.cell};
  std::memcpy(h.frame, frame, sizeof frame);
  h.sum = checksum64(depths.data(), depths.size() * sizeof(float));
  write_cache_file(path, "the shadow cache",
                   {{&h, sizeof h}, {depths.data(), depths.size() * sizeof(float)}});
}

std::shared_ptr<const ShadowMap> cached_shadow_map(const TriangleMesh& mesh,
                                                   const V3d& towards_light, int size,
                                                   const std::string& folder, const Log& log) {
  const uint64_t key = shadow_cache_key(mesh, towards_light, size);
  const std::string path = shadow_cache_path(folder, key);
  ShadowCacheRead r = read_shadow_cache(path, key);
  say_cache_state(log, "shadow map", path, r.state, r.why);
  if (r.state == CacheState::Valid) return std::move(r.map);
  auto map = std::make_shared<const ShadowMap>(mesh, towards_light, size);
  keep_in_cache(log, "shadow map", [&] { write_shadow_cache(path, key, *map); });
  return map;
}

}  // namespace tsun
