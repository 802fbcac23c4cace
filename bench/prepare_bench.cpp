// The surface analysis's speed goal (issue 5): `tsun prepare` on the sample DEM refined once
// (about 3.3 million triangles) in under 5 s on the 2-core machine, with its memory a triangle.
// Run: build/bin/tsun_bench_prepare [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "tsun/core/log.h"
#include "tsun/scene/scene.h"
#include "tsun/style/registry.h"
#include "tsun/surface/analysis.h"
#include "tsun/terrain/terrain.h"

namespace tsun::bench {
namespace {

struct Refined {
  StyleRegistry styles = builtin_styles();
  TerrainReaderRegistry readers = builtin_terrain_readers();
  Scene scene = load_scene(std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river.yaml",
                           {{"terrain.subdivision.level", "1"}}, styles, readers);
  Terrain terrain = load_terrain(readers, scene.terrain, Log());
};

void BM_PrepareSampleRefinedOnce(benchmark::State& state) {
  static Refined r;  // loaded and refined once; the benchmark times the analysis
  const SurfaceParams params = surface_params_from(r.scene.surface);
  SurfaceAnalysis a;
  for (auto _ : state) {
    a = analyse_surface(r.terrain.mesh, params);
    benchmark::DoNotOptimize(a.point_count.data());
  }
  const double F = double(r.terrain.mesh.triangles.size());
  // What the analysis keeps in memory: per face the field, its rates, the counts, level, flags
  // and neighbours; per vertex its one-ring and its faces.
  const double bytes =
      F * (2 * sizeof(V3f) + 4 + 1 + 4 + 4 + 1 + 12 + 1 + 3 * 4) +
      double(a.topology.ring.size() + a.topology.ring_start.size() + a.vertex_face_start.size()) *
          4;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  state.counters["triangles"] = F;
  state.counters["bytes_per_triangle"] = bytes / F;
  state.counters["peak_rss_bytes_per_triangle"] = double(u.ru_maxrss) * 1024 / F;
  state.counters["avg_segments"] = a.average_segments;
  state.counters["smoothing_passes"] = a.smoothing_passes;
}
BENCHMARK(BM_PrepareSampleRefinedOnce)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tsun::bench

BENCHMARK_MAIN();
