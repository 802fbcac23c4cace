// Strokes to ink on paper: the brush lays them, then (unless diffusion is off) the ink diffuses
// through the sheet. The frame renderer and `tsun stroke` both end here.
#pragma once
#include <string>
#include <vector>

#include "tsun/brush/hairy_brush.h"
#include "tsun/core/log.h"
#include "tsun/paper/diffusion.h"
#include "tsun/paper/paper_setup.h"
#include "tsun/paper/paper_sheet.h"
#include "tsun/render/mattes.h"

namespace tsun {

struct InkResult {
  Canvas canvas;
  BrushStats brush;
  DiffusionStats diffusion;
  double brush_seconds = 0, diffusion_seconds = 0;
  DepositShares shares;  // which strokes laid the carbon where, when asked (stroke mattes)
};

// `sheet` is the paper made for this size from `setup` (see make_sheet); it is not read when
// diffusion is off. With `shares`, the result says which strokes laid the ink where. `scale`:
// the canvas's pixels per pixel of a 1080-line frame (HairyBrush's and paper_at_scale's), 1 for
// a picture of its own. `ahead`: the diffusion's planes, made before (diffuse()).
InkResult lay_ink(const std::vector<Stroke>& strokes, uint64_t seed,
                  std::vector<std::string> layer_names, int width, int height,
                  const PaperSetup& setup, const PaperSheet& sheet, bool shares = false,
                  float scale = 1, PlanesAhead* ahead = nullptr);

// Where a shot keeps what it makes once, between processes (shot_cache_folder in
// core/cache_folder.h): its paper sheet (paper_cache.h) and shadow map (view/shadow_cache.h). A
// farm task reads what the first task of the shot, or `tsun prepare`, made.
struct ShotCache {
  std::string folder;
  Log log;
};

// The sheet for a setup (an empty one when diffusion is off: nothing to make), at lay_ink's scale:
// made, or read from `cache` (and written there when it is not yet; cached_paper).
PaperSheet make_sheet(const PaperSetup& setup, int width, int height, double scale = 1,
                      const ShotCache* cache = nullptr);

}  // namespace tsun
