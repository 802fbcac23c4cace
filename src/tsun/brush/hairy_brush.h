// The virtual hairy brush of thesis chapter 5: a contact ellipse of bristles whose centre
// follows the stroke's Cardinal spline, turned to the tangent, each bristle laying ink by its
// pressure weight, its ink load (decreasing, soaking variation, bristle material) and its
// dry-out gaps. Every mark tsun makes goes through paint_strokes().
#pragma once
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "tsun/brush/bristle_sums.h"
#include "tsun/brush/stroke.h"
#include "tsun/paper/canvas.h"
#include "tsun/paper/diffusion.h"

namespace tsun {

// A rectangle of pixels, [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// One stroke made ready to paint: its path as a fine polyline with the brush's state at each
// sample, its bristles with their ink, and their dry-out gaps. A pure function of the stroke
// and the seed, so it is the same on every frame and thread.
struct PreparedStroke {
  int layer = 0;
  uint32_t source = 0;   // its index in the list painted (for the stroke mattes)
  uint32_t start = 0;    // diffusion step at which the stroke begins
  bool at_once = false;  // every segment arrives at `start`
  int canvas_width = 0;  // for the deposits' papel index
  Technique technique = Technique::Vertical;
  BrushParams brush;
  std::vector<V2f> position;                          // path samples
  std::vector<float> arc;                             // arc length at each sample
  std::vector<float> a, b, pressure, ink, footprint;  // per sample; footprint = bristle radius
  // Per sample: the footprint of the brush's model (footprint is never narrower than a pixel's
  // filter), and where footprint is the wider, the share of its pixels' cover the sample lays.
  std::vector<float> model_footprint, coverage;
  std::vector<float> along;  // per sample: the stroke's own length parameter (StrokePoint::along)
  float length = 0;
  BristleArrays bristles;  // sorted by `across`
  // Rows of one value per pixel of path (index = arc length): how dry a track of bristles is
  // there, 0 (lays its ink) to 255 (in a gap: none), read at each pixel's own place along the
  // path. Row 0 is never dry; the bristles of one track share a row.
  std::vector<uint8_t> dry;
  int dry_steps = 0;
  PixelBox bounds;  // every pixel the stroke can touch, clipped to the canvas
};

// Where a brush's marks go: straight onto the canvas (ink over ink by eq. 5.5), or, when the
// ink is to diffuse, into a list of deposits timed by stroke segmentation (thesis Fig 4.5): a
// pixel's deposit arrives at step start + (its place along the stroke) / segment_pixels (at
// start for a stroke laid at once).
struct PaintTarget {
  Canvas* canvas = nullptr;
  std::vector<InkDeposit>* deposits = nullptr;
  float segment_pixels = 16;
  // When asked, whose the deposits are: a run is opened as each stroke starts painting.
  std::vector<TiledDeposits::SourceRun>* sources = nullptr;
};

// Per-thread working memory of HairyBrush::paint, reused between strokes.
struct BrushScratch {
  std::vector<float> distance2, t;
  std::vector<int32_t> segment, touched;
};

class HairyBrush {
 public:
  // `scale`: the canvas's pixels per pixel at 1080 lines, the brush's model. A frame paints
  // the model of a 1080-line frame at its own size (widths are scaled by the styles), so a
  // half-size proxy lays the same ink in the same places; `tsun stroke` and paint2d use 1.
  explicit HairyBrush(uint64_t seed, float scale = 1) : seed_(seed), scale_(scale) {}

  // Works out, once per brush layout, what a canvas under 1080 lines needs to prepare these
  // strokes (prepare() works it out per stroke for a brush not readied). Before prepare().
  void ready_footprints(const std::vector<Stroke>& strokes);

  PreparedStroke prepare(const Stroke& stroke, int canvas_width, int canvas_height) const;

  // Lays the part of the stroke inside `box` on the canvas and returns how many bristle
  // deposits that took.
  uint64_t paint(const PreparedStroke& stroke, const PixelBox& box, BrushScratch& scratch,
                 PaintTarget& target) const;

 private:
  uint64_t seed_;
  float scale_;
  // Per brush layout (base_angle, bristles_per_radius): its painted widths over beta.
  std::map<std::pair<float, int>, std::vector<float>> footprint_tables_;
};

struct BrushStats {
  uint64_t strokes = 0;
  uint64_t bristle_deposits = 0;  // (bristle, pixel) pairs the brush worked out
};

// Paints strokes in (layer, id) order: tiles of the canvas in parallel, strokes in order within
// a tile, so the pixels are the same for any thread count. `scale`: HairyBrush's.
BrushStats paint_strokes(const std::vector<Stroke>& strokes, uint64_t seed, Canvas& canvas,
                         float scale = 1);

// The same, as deposits for ink diffusion: each tile's in stroke order (deterministic). With
// `sources`, deposits.sources holds per tile which stroke (its index in `strokes`) laid each run.
BrushStats paint_strokes(const std::vector<Stroke>& strokes, uint64_t seed, int width, int height,
                         float segment_pixels, TiledDeposits& deposits, bool sources = false,
                         float scale = 1);

}  // namespace tsun
