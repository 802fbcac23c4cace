#include "tsun/paper/paper_cache.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "tsun/core/cache_file.h"
#include "tsun/core/hash.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'T', 'S', 'U', 'N', 'P', 'A', 'P', 'R'};
constexpr uint32_t kVersion = 1;  // bump when the layout changes
constexpr int kPlanes = 10;       // absorbency, hole, the eight pulls

struct Header {
  char magic[8];
  uint32_t version;
  uint32_t planes;
  uint64_t key;
  int32_t width, height, stride, pad;
  uint64_t grid_size;      // floats a plane
  uint64_t sums[kPlanes];  // checksum64 of each plane
};

std::array<const ZeroPagesVector<float>*, kPlanes> planes_of(const PaperSheet& s) {
  return {&s.absorbency, &s.hole,    &s.pull[0], &s.pull[1], &s.pull[2],
          &s.pull[3],    &s.pull[4], &s.pull[5], &s.pull[6], &s.pull[7]};
}

}  // namespace

uint64_t paper_cache_key(const PaperParams& p, int width, int height, uint64_t seed) {
  // The parameters make_paper reads (fmt writes a float's shortest exact form), then the
  // values of a small sheet of this build: a changed recipe, or one that reads another
  // parameter, gives a new key. The flow's parameters and the colour are not the sheet's.
  const std::string text = fmt::format(
      "{}x{} seed={} absorbency={},{} grain={} fibres={} fibre={},{},{},{} weave={},{} "
      "hole={},{} weights={},{}",
      width, height, seed, p.absorbency_base, p.absorbency_var, p.grain, int(p.fibres),
      p.fibre_strength, p.fibre_length, p.fibre_density, p.fibre_absorbency, p.weave_period,
      p.weave_aspect, p.hole_base, p.hole_var, p.absorbency_weight, p.texture_weight);
  uint64_t h = checksum64(text.data(), text.size(), kVersion);
  const PaperSheet sample = make_paper(p, 48, 40, seed);
  for (const ZeroPagesVector<float>* plane : planes_of(sample))
    h = checksum64(plane->data(), plane->size() * sizeof(float), h);
  return h;
}

std::string paper_cache_path(const std::string& folder, uint64_t key) {
  return (fs::path(folder) / fmt::format("paper-{:016x}.tpaper", key)).string();
}

PaperCacheRead read_paper_cache(const std::string& path, uint64_t key, int width, int height) {
  PaperCacheRead r;
  auto corrupt = [&](std::string why) {
    r.state = CacheState::Corrupt;
    r.why = std::move(why);
    r.sheet = {};
    return std::move(r);
  };
  const CacheFileReader in(path);
  Header h{};
  if (CacheHeaderCheck c =
          check_cache_header(in, h, kMagic, "paper cache", kVersion, key, "made for other paper");
      c.state != CacheState::Valid) {
    r.state = c.state, r.why = std::move(c.why);
    return r;
  }
  if (h.planes != kPlanes) return corrupt(fmt::format("{} planes, not {}", h.planes, kPlanes));
  PaperSheet& s = r.sheet;
  s.width = width, s.height = height, s.stride = PaperSheet::stride_for(width);
  const size_t n = s.grid_size();
  if (h.width != width || h.height != height || h.stride != s.stride || h.grid_size != n)
    return corrupt(
        fmt::format("its header says {}x{}, its key {}x{}", h.width, h.height, width, height));
  const uint64_t expect = sizeof h + uint64_t(kPlanes) * n * sizeof(float);
  if (uint64_t(in.size()) != expect)
    return corrupt(fmt::format("{} bytes where its header promises {}", in.size(), expect));
  s.absorbency.resize(n), s.hole.resize(n);
  for (auto& plane : s.pull) plane.resize(n);
  const auto planes = planes_of(s);
  // Plane by plane in parallel: each is read into its own fresh pages and checked.
  std::array<uint8_t, kPlanes> whole{};
  tbb::parallel_for(0, kPlanes, [&](int k) {
    float* data = const_cast<float*>(planes[size_t(k)]->data());
    const size_t bytes = n * sizeof(float);
    if (in.read_at(data, bytes, off_t(sizeof h + size_t(k) * bytes)) != bytes) return;
    whole[size_t(k)] = checksum64(data, bytes) == h.sums[k];
  });
  for (int k = 0; k < kPlanes; ++k)
    if (!whole[size_t(k)]) return corrupt(fmt::format("plane {}'s checksum does not match", k));
  r.state = CacheState::Valid;
  return r;
}

PaperCacheHeader paper_cache_file_header(const std::string& path) {
  const CacheFileReader in(path);
  Header h{};
  if (!in.open() || !read_cache_header(in, &h, sizeof h, kMagic, "paper cache").empty()) return {};
  return {h.key, h.width, h.height};
}

void write_paper_cache(const std::string& path, uint64_t key, const PaperSheet& s) {
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.version = kVersion, h.planes = kPlanes, h.key = key;
  h.width = s.width, h.height = s.height, h.stride = s.stride;
  h.grid_size = s.grid_size();
  const auto planes = planes_of(s);
  tbb::parallel_for(0, kPlanes, [&](int k) {
    h.sums[k] = checksum64(planes[size_t(k)]->data(), planes[size_t(k)]->size() * sizeof(float));
  });
  std::vector<std::pair<const void*, size_t>> blocks{{&h, sizeof h}};
  for (const ZeroPagesVector<float>* plane : planes)
    blocks.emplace_back(plane->data(), plane->size() * sizeof(float));
  write_cache_file(path, "the paper cache", blocks);
}

PaperSheet cached_paper(const PaperParams& params, int width, int height, uint64_t seed,
                        const std::string& folder, const Log& log) {
  const uint64_t key = paper_cache_key(params, width, height, seed);
  const std::string path = paper_cache_path(folder, key);
  PaperCacheRead r = read_paper_cache(path, key, width, height);
  say_cache_state(log, "paper sheet", path, r.state, r.why);
  if (r.state == CacheState::Valid) return std::move(r.sheet);
  PaperSheet sheet = make_paper(params, width, height, seed);
  keep_in_cache(log, "paper sheet", [&] { write_paper_cache(path, key, sheet); });
  return sheet;
}

}  // namespace tsun
