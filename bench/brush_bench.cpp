// The brush's speed goal (issue 3): 10,000 strokes of about 100 pixels, 6 pixels wide, with the
// 40-bristle default brush, on a 1920x1080 sheet, in under 0.5 s on the 2-core machine.
// Run: build/bin/tsun_bench_brush [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <cmath>

#include "tsun/brush/hairy_brush.h"
#include "tsun/core/random.h"

namespace tsun::bench {
namespace {

// Gently curving strokes, 100 pixels long, scattered over the sheet; a third slanted.
std::vector<Stroke> benchmark_strokes(int count, int W, int H) {
  std::vector<Stroke> out;
  for (int i = 0; i < count; ++i) {
    auto u = [&](uint64_t k) { return float(random_uniform({2024, uint64_t(i), k})); };
    Stroke s;
    s.id = uint64_t(i);
    s.technique = i % 3 == 0 ? Technique::Slanted : Technique::Vertical;
    float angle = 6.2831853f * u(0), bend = 0.6f * (u(1) - 0.5f);
    V2f p(W * u(2), H * u(3));
    for (int k = 0; k < 5; ++k) {
      s.points.push_back({p, 2, 3, 0.6f + 0.4f * u(10 + k), 1});
      p += V2f(std::cos(angle), std::sin(angle)) * 25;
      angle += bend;
    }
    out.push_back(std::move(s));
  }
  return out;
}

void BM_Paint10kStrokes1080p(benchmark::State& state) {
  const std::vector<Stroke> strokes = benchmark_strokes(10000, 1920, 1080);
  uint64_t deposits = 0;
  for (auto _ : state) {
    Canvas canvas(1920, 1080, {"strokes"});
    BrushStats stats = paint_strokes(strokes, 1, canvas);
    benchmark::DoNotOptimize(canvas.layer(0).data());
    deposits = stats.bristle_deposits;
  }
  state.counters["bristles"] = BrushParams().bristle_count();
  state.counters["bristle_deposits"] = double(deposits);
  state.counters["deposits_per_s"] =
      benchmark::Counter(double(deposits) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Paint10kStrokes1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tsun::bench

BENCHMARK_MAIN();
