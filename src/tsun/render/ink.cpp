#include "tsun/render/ink.h"

#include <chrono>

#include "tsun/paper/paper_cache.h"

namespace tsun {

namespace {
double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

InkResult lay_ink(const std::vector<Stroke>& strokes, uint64_t seed,
                  std::vector<std::string> layer_names, int W, int H, const PaperSetup& setup,
                  const PaperSheet& sheet, bool shares, float scale, PlanesAhead* ahead) {
  InkResult out{Canvas(W, H, std::move(layer_names)), {}, {}, 0, 0, {}};
  DiffusionSettings settings = setup.diffusion_settings();
  settings.segment_pixels *= scale;                 // pixels at 1080 lines
  settings.time_step = diffusion_time_step(scale);  // steps at 1080 lines
  auto t0 = std::chrono::steady_clock::now();
  if (!settings.enabled) {
    out.brush = paint_strokes(strokes, seed, out.canvas, scale);
    if (shares) {  // the same marks once more, as deposits, to say whose they are
      TiledDeposits deposits;
      paint_strokes(strokes, seed, W, H, settings.segment_pixels, deposits, true, scale);
      out.shares = deposit_shares(deposits);
    }
    out.brush_seconds = since(t0);
    return out;
  }
  TiledDeposits deposits;
  out.brush = paint_strokes(strokes, seed, W, H, settings.segment_pixels, deposits, shares, scale);
  if (shares) {
    out.shares = deposit_shares(deposits);
    std::vector<std::vector<TiledDeposits::SourceRun>>().swap(deposits.sources);
  }
  out.brush_seconds = since(t0);
  t0 = std::chrono::steady_clock::now();
  out.diffusion = diffuse(sheet, paper_at_scale(setup.params(), scale), settings,
                          std::move(deposits), out.canvas, ahead);
  out.diffusion_seconds = since(t0);
  return out;
}

PaperSheet make_sheet(const PaperSetup& setup, int W, int H, double scale, const ShotCache* cache) {
  if (!setup.diffusion_settings().enabled) return {};
  const PaperParams params = paper_at_scale(setup.params(), scale);
  if (!cache) return make_paper(params, W, H, setup.seed);
  return cached_paper(params, W, H, setup.seed, cache->folder, cache->log);
}

}  // namespace tsun
