// Ink diffusion in paper (thesis chapter 4): water flows from papel to papel, pulled by the
// water gradient, the neighbours' absorbency, the fibres and its own inertia (4.3), carrying
// the carbon it can (diameter and mass filters, 4.2.2), evaporating as it goes (4.4.2); ink left
// on the surface refills the paper (4.4.3); strokes arrive segment by segment (Fig 4.5).
#pragma once
#include <cstdint>
#include <future>
#include <vector>

#include "tsun/paper/canvas.h"
#include "tsun/paper/paper_params.h"
#include "tsun/paper/paper_sheet.h"

namespace tsun {

struct DiffusionSettings {
  bool enabled = true;
  float humidity = 0.5f;      // H of 4.4.2, 0..1
  int max_steps = 40;         // the simulation stops here at the latest
  float stop_water = 0.02f;   // ...or once the paper holds less than this share of the water
  float segment_pixels = 16;  // stroke segmentation: pixels of a stroke laid down per step
  int style_delay = 0;        // steps from one style's strokes to the next's
  // Tiles where no papel holds free water only evaporate, without working out their flows
  // (the result is the same to the bit; tests turn it off to check that).
  bool still_tiles = true;
  // A row of a tile 32 papels wide gathers its neighbours' water and carbon eight papels at
  // once, its sums in registers (the same bits; tests turn it off to check that).
  bool whole_rows = true;
  // Steps above (max_steps, style_delay, a deposit's step) each simulated step stands for: a
  // frame under 1080 lines takes longer steps over its coarser papels (diffusion_time_step in
  // paper_params.h). Evaporation and refill per simulated step are those of this many steps.
  double time_step = 1;
};

const std::vector<ParamDecl>& diffusion_param_decls();
DiffusionSettings diffusion_settings_from(const ParamSet& set);

// What one stroke laid on one papel, and when (the step its segment touches the paper).
struct InkDeposit {
  uint32_t papel;  // y * width + x
  uint32_t step;
  uint32_t layer;
  float water;
  float fine, coarse;  // carbon by particle size (1 = a full-black mark on capacity-1 paper)
};

struct DiffusionStats {
  int steps = 0;
  double carbon_in = 0, carbon_out = 0;  // deposited; in the paper at the end
  double water_in = 0, water_left = 0, water_evaporated = 0;
  uint64_t papel_updates = 0;  // papels simulated, summed over the steps
  // What those updates moved, for the benchmark's byte count: of papel_updates, those in still
  // tiles (no free water: they only evaporate); carbon planes updated or copied, a papel each;
  // papels and carbon planes refilled from the surface.
  uint64_t still_papel_updates = 0, carbon_plane_updates = 0;
  uint64_t refill_papel_updates = 0, refill_plane_updates = 0;
};

// A frame's deposits as the brush paints them: one list per 64x64-papel tile of the sheet
// (row-major), each in the order its strokes were painted. A tile's deposits land only on its
// own papels, so the diffusion lays the tiles in parallel and every papel still receives its
// ink in the same order; nothing is copied into one long list.
struct TiledDeposits {
  static constexpr int kTile = 64;
  int width = 0, height = 0, tiles_x = 0;
  std::vector<std::vector<InkDeposit>> tiles;
  // When the brush was asked (the stroke mattes): per tile, whose its deposits are, as runs:
  // from deposit `first` on (to the next run's first), stroke `stroke`'s. A tile paints its
  // strokes one after another, so a run a stroke, not a stroke's index beside every deposit.
  struct SourceRun {
    uint32_t first, stroke;
  };
  std::vector<std::vector<SourceRun>> sources;

  TiledDeposits() = default;
  TiledDeposits(int width, int height);
  size_t tile_of(uint32_t papel) const;
  void add(const InkDeposit& d) { tiles[tile_of(d.papel)].push_back(d); }  // after the others
  size_t size() const;
  std::vector<InkDeposit> flat() const;  // tile after tile, each as painted
};

// The papel planes diffuse() works in, made before it needs them. A fresh page costs whoever
// first writes it a fault and the kernel's zeroing, which on a virtual machine is slower than
// the diffusion's own work on the page, so a render makes its first frame's planes on a core
// the set-up leaves idle (reading the terrain and the caches is mostly one thread).
class PlanesAhead {
 public:
  // Starts making `count` planes of zeros for a sheet of width x height papels, on a thread of
  // its own, writing each page once so that it is faulted in.
  PlanesAhead(int width, int height, int count);
  // A plane of `papels` zeros, once made (waiting for it), while any of that size are left;
  // else an empty one. Not to be called from two threads at once.
  ZeroPagesVector<float> take(size_t papels);
  // Frees those not taken (diffuse() does, before the canvas is made).
  void free_rest();

 private:
  size_t papels_ = 0;
  std::future<std::vector<ZeroPagesVector<float>>> making_;
  std::vector<ZeroPagesVector<float>> made_;
};
// The planes diffuse() uses at most for `layers` ink layers.
int planes_diffused(int layers);

// Lays the deposits on the paper over time and lets them diffuse; the canvas receives each
// layer's ink density (carbon over capacity, 4.4.4) and the water left. Deposits of one step
// land in the order given (for a papel, the only order that matters). With `ahead`, its planes
// are taken before fresh ones; the pixels are the same either way.
DiffusionStats diffuse(const PaperSheet& paper, const PaperParams& params,
                       const DiffusionSettings& settings, TiledDeposits deposits, Canvas& canvas,
                       PlanesAhead* ahead = nullptr);
// The same for any list of deposits (a drop, a test), put in their tiles first.
DiffusionStats diffuse(const PaperSheet& paper, const PaperParams& params,
                       const DiffusionSettings& settings, const std::vector<InkDeposit>& deposits,
                       Canvas& canvas, PlanesAhead* ahead = nullptr);

}  // namespace tsun
