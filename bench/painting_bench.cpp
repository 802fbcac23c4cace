// The whole ink painting of issue 6's goal: the four-style sample (outline, boneless,
// hemp-fiber, lotus-leaf, axe-cut; brush and diffusion) at 1920x1080, frame 1, the surface
// analysis made once beforehand (as `tsun prepare` would). bench/freestyle/compare.sh runs it
// beside Blender's Freestyle drawing only the outlines of the same mesh and camera.
// Run: build/bin/tsun_bench_painting [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include "tsun/output/colour.h"
#include "tsun/render/frame.h"
#include "tsun/surface/analysis.h"
#include "tsun/terrain/registry.h"

namespace tsun::bench {
namespace {

struct Painting1080 {
  StyleRegistry styles = builtin_styles();
  TerrainReaderRegistry readers = builtin_terrain_readers();
  Scene scene = load_scene(std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river_tsun.yaml",
                           {{"render.width", "1920"}, {"render.height", "1080"}}, styles, readers);
  Terrain terrain = load_terrain(readers, scene.terrain, Log());
  SurfaceAnalysis surface = analyse_surface(terrain.mesh, surface_params_from(scene.surface));
  ColourManager colour{find_ocio_config("")};
  Shot shot{scene, terrain, styles, colour};
  Painting1080() { shot.set_surface(&surface); }
};

void BM_FourStylePainting1080p(benchmark::State& state) {
  static Painting1080 p;
  for (auto _ : state) {
    FrameStats stats;
    RenderedFrame f = render_frame(p.shot, 1, stats);
    benchmark::DoNotOptimize(f.painting.ink.data());
    for (auto& [stage, sec] : stats.seconds) state.counters[stage] += sec;
    int strokes = 0;
    for (auto& [style, n] : stats.strokes) strokes += n;
    state.counters["stroke_count"] = strokes;
  }
  // Seconds per stage (the "strokes" stage makes them), averaged over the iterations.
  for (auto& [name, c] : state.counters)
    if (name != "stroke_count") c = benchmark::Counter(c.value / double(state.iterations()));
}
BENCHMARK(BM_FourStylePainting1080p)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace tsun::bench

BENCHMARK_MAIN();
