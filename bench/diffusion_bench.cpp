// The diffusion's speed goals (issue 4), on the sample's frame 1 at 1920x1080: the whole
// diffusion under 2 s on the 2-core machine, and each step moving its data at no less than half
// the bandwidth of a plain copy of as many bytes (BM_CopySameArrays, in the same run; issue 17
// counts the bytes honestly: bytes_moved below).
// Run: build/bin/tsun_bench_diffusion [--benchmark_repetitions=3] [--threads=N]
// (--threads=1 runs every tile on the calling thread, as cachegrind needs to count the bytes of
// the whole diffusion: `make bench` does so, bench/table.py's diffusion_cachegrind().)
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>

#include "bench_shot.h"
#include "tsun/render/ink.h"

namespace tsun::bench {
namespace {

// The bytes a run moves through main memory, counted from what it did (DiffusionStats):
// - a papel of a tile that flows reads water and the inflow momentum (3 floats) and the paper's
//   planes (hole, absorbency and the eight pull planes: 10 floats; what the paper holds and
//   passes on, and the pulls' sum, are worked out from them), and writes water and momentum
//   (3): 64 bytes. Its flows and mobilities live in a per-tile stack buffer and never reach
//   memory; the one-papel halo around a tile is counted once, with the tile that owns it (a
//   lower bound);
// - a papel of a still tile (no free water) reads water and absorbency and writes water and
//   momentum: 20 bytes;
// - a carbon plane updated or copied: 8 bytes a papel (read one buffer, write the other);
// - a papel refilled from the surface: water and surface water read and written, 16 bytes, and
//   16 more for each carbon plane refilled.
// Writes are counted once (as the copy's are), though a cache line written is also read first.
// This is an upper bound: cachegrind, simulating this machine's 32 MiB last-level cache on one
// thread, finds two thirds of it reaching memory (36.6 B a papel update against 56.3 counted,
// 2026-12-25): some of the rows a step reads are still in the cache from the step before.
// `make bench` prints both, and the bandwidth with cachegrind's bytes.
double bytes_moved(const DiffusionStats& s) {
  const double full = double(s.papel_updates - s.still_papel_updates);
  return 64 * full + 20 * double(s.still_papel_updates) + 8 * double(s.carbon_plane_updates) +
         16 * double(s.refill_papel_updates) + 16 * double(s.refill_plane_updates);
}

struct Frame {
  BenchShot shot;
  TiledDeposits deposits;
  Frame() {
    const Scene& scene = shot.scene;
    const ViewCamera camera = shot.shot.camera(1);
    ViewBuffers view = trace_view(shot.terrain.mesh, camera);
    const Shading shading = shot.shot.shading(view, camera);
    shade_view(view, camera, shading);
    // The strokes as render_frame() makes them, so the deposits are the render's.
    std::vector<Stroke> strokes;
    for (std::vector<Stroke>& style :
         style_strokes(shot.shot, camera, view, shading, shot.shot.surface(), 1))
      for (Stroke& s : style) strokes.push_back(std::move(s));
    paint_strokes(strokes, scene.seed, scene.render.width, scene.render.height,
                  scene.paper.diffusion_settings().segment_pixels, deposits);
  }
};

Frame& frame() {
  static Frame f;  // built once; benchmarks only read it
  return f;
}

DiffusionStats last_run;

void BM_DiffuseSampleFrame1080p(benchmark::State& state) {
  Frame& f = frame();
  const Scene& scene = f.shot.scene;
  const PaperParams params = scene.paper.params();
  const DiffusionSettings settings = scene.paper.diffusion_settings();
  DiffusionStats stats;
  for (auto _ : state) {
    Canvas canvas(scene.render.width, scene.render.height, {"outline"});
    stats = diffuse(f.shot.shot.sheet(), params, settings, f.deposits, canvas);
    benchmark::DoNotOptimize(canvas.layer(0).data());
  }
  last_run = stats;
  state.counters["steps"] = stats.steps;
  state.counters["papel_updates"] = double(stats.papel_updates);
  state.counters["updates_per_s"] = benchmark::Counter(
      double(stats.papel_updates) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["bytes_per_s"] =
      benchmark::Counter(bytes_moved(stats) * state.iterations(), benchmark::Counter::kIsRate,
                         benchmark::Counter::kIs1024);
  state.counters["bytes_per_update"] = bytes_moved(stats) / double(stats.papel_updates);
  state.counters["still_share"] = double(stats.still_papel_updates) / double(stats.papel_updates);
}
BENCHMARK(BM_DiffuseSampleFrame1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

// A plain copy of as many bytes as one average diffusion step moves.
void BM_CopySameArrays(benchmark::State& state) {
  Frame& f = frame();
  const Scene& scene = f.shot.scene;
  if (last_run.steps == 0) {
    Canvas canvas(scene.render.width, scene.render.height, {"outline"});
    last_run = diffuse(f.shot.shot.sheet(), scene.paper.params(), scene.paper.diffusion_settings(),
                       f.deposits, canvas);
  }
  const size_t bytes = size_t(bytes_moved(last_run) / std::max(1, last_run.steps));
  std::vector<char> from(bytes / 2, 1), to(bytes / 2, 0);
  for (auto _ : state) {
    std::memcpy(to.data(), from.data(), from.size());
    benchmark::DoNotOptimize(to.data());
  }
  state.counters["bytes_per_s"] =
      benchmark::Counter(double(from.size()) * 2 * state.iterations(), benchmark::Counter::kIsRate,
                         benchmark::Counter::kIs1024);
}
BENCHMARK(BM_CopySameArrays)->Unit(benchmark::kMillisecond)->UseRealTime();

// Making the sheet the diffusion runs on: a per-process cost every farm task pays before its
// first frame (issue 17), at the sample's 1920x1080.
void BM_MakePaperSheet1080p(benchmark::State& state) {
  const Scene& scene = frame().shot.scene;
  for (auto _ : state) {
    PaperSheet sheet = make_sheet(scene.paper, scene.render.width, scene.render.height, 1);
    benchmark::DoNotOptimize(sheet.pull[0].data());
  }
  state.counters["papels"] = double(scene.render.width) * scene.render.height;
}
BENCHMARK(BM_MakePaperSheet1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tsun::bench

// Google Benchmark's own flags, and --threads=N (N > 0) to hold TBB to N threads.
int main(int argc, char** argv) {
  std::unique_ptr<tbb::global_control> threads;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    constexpr std::string_view kFlag = "--threads=";
    const std::string_view arg = argv[i];
    if (arg.substr(0, kFlag.size()) != kFlag) {
      argv[kept++] = argv[i];
      continue;
    }
    const int n = std::atoi(argv[i] + kFlag.size());
    if (n < 1) {
      std::fprintf(stderr, "tsun_bench_diffusion: --threads wants a count of 1 or more, not %s\n",
                   argv[i] + kFlag.size());
      return 2;
    }
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    size_t(n));
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
