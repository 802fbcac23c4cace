// Run: build/bin/tsun_bench_outline [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include "bench_shot.h"

namespace tsun::bench {
namespace {

BenchShot& shot() {
  static BenchShot s(std::vector<Override>{{"diffusion.enabled", "false"}});  // loaded once
  return s;
}

// The whole outline frame: view buffers, silhouettes and chains, brush, composite.
void BM_OutlineFrame1080p(benchmark::State& state) {
  BenchShot& s = shot();
  for (auto _ : state) {
    FrameStats stats;
    RenderedFrame f = render_frame(s.shot, 1, stats);
    benchmark::DoNotOptimize(f.painting.ink.data());
    for (auto& [stage, sec] : stats.seconds) state.counters[stage] += sec;
    state.counters["stroke_count"] = stats.strokes["outline"];
  }
  for (auto& [name, c] : state.counters)
    if (name != "stroke_count") c = benchmark::Counter(c.value / state.iterations());
  state.counters["triangles"] = double(s.terrain.mesh.triangles.size());
}
BENCHMARK(BM_OutlineFrame1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tsun::bench

BENCHMARK_MAIN();
