// Surface caches (.tsurf): whatever the bytes, Valid only if every field is sound; the
// analysis a Valid read returns is then walked as a style would.
#include "fuzz_input.h"
#include "tsun/surface/surface_cache.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = tsun::fuzz::as_file(data, size, ".tsurf");
  const tsun::CacheRead r = tsun::read_surface_cache(path, tsun::surface_cache_file_key(path));
  if (r.state == tsun::CacheState::Valid) {
    const tsun::SurfaceAnalysis& a = r.analysis;
    double sum = 0;
    for (size_t s = 0; s < a.streamline_count(); ++s) sum += a.point_count[s] + a.crossed[s];
    for (const auto& across : a.topology.across) sum += across[0] + across[1] + across[2];
    for (size_t v = 0; v + 1 < a.topology.ring_start.size(); ++v)
      for (uint32_t i = a.topology.ring_start[v]; i < a.topology.ring_start[v + 1]; ++i)
        sum += a.topology.ring[i];
    for (size_t f = 0; f < a.field.size(); ++f) sum += a.level[f] + a.ridge[f];
    if (sum == 42.4242) std::puts("");  // keeps the walk
  }
  return 0;
}
