// GCC notes that a 32-byte vector (f8 below, and paper_sheet.h's water_held and out_rate taking
// one) is passed differently with AVX: they are all inlined, so no call passes one. Before the
// includes, so the note is off for the headers' templates too.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "tsun/paper/diffusion.h"

#include "tsun/core/huge_pages.h"
#include "tsun/core/lanes.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace tsun {

const std::vector<ParamDecl>& diffusion_param_decls() {
  static const std::vector<ParamDecl> decls{
      ParamDecl::boolean("enabled", true, "diffuse the ink (false: the brush's marks as laid)"),
      ParamDecl::real("humidity", 0.5, 0, 1, "H of the evaporation E = h(1 - H) x water"),
      ParamDecl::integer("max_steps", 40, 0, 100000,
                         "steps at most (how far ink can travel from a stroke)"),
      ParamDecl::real("stop_water", 0.02, 0, 1,
                      "stop once the paper holds less than this share of the water laid"),
      ParamDecl::real("segment_pixels", 16, 0.1, 1e6,
                      "stroke segmentation: pixels of a stroke laid down per step"),
      ParamDecl::integer("style_delay", 0, 0, 100000,
                         "steps between one style's strokes and the next's, in the order the "
                         "styles are listed (a wash can dry before the texture goes on)"),
  };
  return decls;
}

DiffusionSettings diffusion_settings_from(const ParamSet& p) {
  DiffusionSettings s;
  s.enabled = p.boolean("enabled");
  s.humidity = float(p.real("humidity"));
  s.max_steps = int(p.integer("max_steps"));
  s.stop_water = float(p.real("stop_water"));
  s.segment_pixels = float(p.real("segment_pixels"));
  s.style_delay = int(p.integer("style_delay"));
  return s;
}

namespace {

// Carbon particles by how finely the ink was ground (4.2.2): diameter (in fine particle
// diameters) and mass.
constexpr int kClasses = 2;
constexpr float kDiameter[kClasses] = {1.0f, 2.5f};
constexpr float kMass[kClasses] = {1.0f, 6.0f};
constexpr int kTile = 32;
// A papel grid of the simulation, zero when made: fresh pages, faulted in by the tiles that use
// them, in parallel, rather than zeroed by one thread first (ZeroPages).
using Plane = ZeroPagesVector<float>;
constexpr float kDry = 1e-7f;  // water below this is gone
// 1 / the length of each neighbour direction (diagonals are sqrt 2 long).
constexpr float kInvLength[8] = {1, 0.70710678f, 1, 0.70710678f, 1, 0.70710678f, 1, 0.70710678f};

// Eight floats at once, for a whole tile row's sums: a ymm register in the AVX2 clone, two SSE
// halves in the baseline. Lane by lane the same operations as the scalar loops (lanes.h).
using f8 = float __attribute__((vector_size(32)));
using i8 = int32_t __attribute__((vector_size(32)));  // masks: -1 true, 0 false

// Four or eight lanes, for a loop written once for either width: eight at a time where a row
// has room, four for the rest. Lane by lane the same operations either way.
struct FourLanes {
  using F = lanes::f4;
  using I = lanes::i4;
  static constexpr int kWidth = 4;
  static I index(int first) { return lanes::lane_index(first); }
  static bool any(I m) { return lanes::any(m); }
};
struct EightLanes {
  using F = f8;
  using I = i8;
  static constexpr int kWidth = 8;
  static I index(int first) { return I{0, 1, 2, 3, 4, 5, 6, 7} + first; }
  static bool any(I m) { return (m[0] | m[1] | m[2] | m[3] | m[4] | m[5] | m[6] | m[7]) != 0; }
};
template <typename V>
TSUN_INLINE V load_lanes(const float* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename V>
TSUN_INLINE void store_lanes(float* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// p[0 .. n) = 0 by vector stores. A tile's rows are short (32 to 36 floats), and memset's
// start-up (rep stos) cost more than the stores: a sixth of a tile's step went to it.
// (The empty asm hides the count from GCC, which would make each loop a memset call again.)
TSUN_INLINE void zero_floats(float* p, int n) {
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    store_lanes(p + i, f8{});
    asm("" : "+r"(i));
  }
  for (; i + 4 <= n; i += 4) {
    store_lanes(p + i, lanes::f4{});
    asm("" : "+r"(i));
  }
  for (; i < n; ++i) {
    p[i] = 0;
    asm("" : "+r"(i));
  }
}

// sum + p[0] + p[1] + ... + p[n - 1], one after another (the order its last bits depend on).
// Out of line so the running sum stays in a register: inlined into a tile's step, the compiler
// kept it on the stack, and each add waited on a store and a load (a seventh of the step).
[[gnu::noinline]] double add_in_order(double sum, const float* p, int n) {
  for (int i = 0; i < n; ++i) sum += p[i];
  return sum;
}

// The simulation's state: double-buffered water, inflow momentum and carbon (per layer and
// particle size) and the ink still on the surface.
class InkFlow {
 public:
  InkFlow(const PaperSheet& paper, const PaperParams& params, const DiffusionSettings& settings,
          int layers, PlanesAhead* ahead)
      : ahead_(ahead),
        paper_(paper),
        params_(params),
        W_(paper.width),
        H_(paper.height),
        S_(paper.stride),
        layers_(layers),
        tiles_x_((W_ + kTile - 1) / kTile),
        tiles_y_((H_ + kTile - 1) / kTile) {
    for (int b = 0; b < 2; ++b) {
      water_[b] = new_plane(), mx_[b] = new_plane(), my_[b] = new_plane();
      carbon_[b].assign(size_t(layers) * kClasses, {});
    }
    surface_water_ = new_plane();
    surface_carbon_.assign(size_t(layers) * kClasses, {});
    on_surface_.assign(size_t(layers) * kClasses, {});
    const size_t tiles = size_t(tiles_x_) * tiles_y_;
    wet_.assign(tiles, 0), surface_rows_.assign(tiles, 0);
    agree_rows_.assign(tiles, 0), agree_planes_.assign(tiles, 0);
    flowing_.assign(tiles, 0), synced_.assign(tiles, 0);
    traffic_.assign(tiles, {});
    ran_.assign(tiles, 0), ran_before_.assign(tiles, 0);
    tile_water_.assign(tiles, 0), tile_evaporated_.assign(tiles, 0);
    evaporation_ = params.evaporation * (1 - settings.humidity);
    refill_ = params.refill;
    if (settings.time_step != 1) {  // what is left after time_step steps, as one step's share
      const double dt = settings.time_step;
      evaporation_ = float(1 - std::pow(1 - double(evaporation_), dt));
      refill_ = float(1 - std::pow(1 - double(refill_), dt));
    }
    still_tiles_ = settings.still_tiles;
    whole_rows_ = settings.whole_rows;
    for (int k = 0; k < 8; ++k) offset_[k] = long(kNeighbourDy[k]) * S_ + kNeighbourDx[k];
  }

  // Carbon planes are made when ink of that layer and size first arrives.
  Plane& carbon(int buffer, int plane) {
    auto& c = carbon_[buffer][plane];
    if (c.empty()) c = new_plane();
    return c;
  }
  // Per carbon plane and tile: whether the tile has ever held that carbon. A tile whose
  // neighbourhood never has needs no work on that plane.
  std::vector<uint8_t>& inked(int plane) {
    if (inked_.size() <= size_t(plane)) inked_.resize(size_t(plane) + 1);
    if (inked_[plane].empty()) inked_[plane].assign(wet_.size(), 0);
    return inked_[plane];
  }
  Plane& surface_carbon(int plane) {
    auto& c = surface_carbon_[plane];
    if (c.empty()) c = new_plane(), on_surface_[plane].assign(wet_.size(), 0);
    return c;
  }

  // Makes the buffers of a carbon plane before ink of its layer and size first arrives (in
  // one thread: lay() then runs in parallel and only writes into them).
  void use_plane(int plane) {
    carbon(cur_, plane), carbon(1 - cur_, plane), surface_carbon(plane), inked(plane);
  }
  // A deposit: the paper takes `uptake` of it at once, the rest waits on the surface. It goes
  // on planes made by use_plane(). Deposits of different 64x64 tiles touch
  // different papels and different diffusion tiles, so tiles may be laid in parallel.
  void lay(const InkDeposit& d) {
    const int x = int(d.papel % uint32_t(W_)), y = int(d.papel / uint32_t(W_));
    const size_t i = paper_.index(x, y);
    const size_t t = tile_of(x, y);
    const float now = params_.uptake, later = 1 - params_.uptake;
    water_[cur_][i] += d.water * now;
    surface_water_[i] += d.water * later;
    const float amount[kClasses] = {d.fine, d.coarse};
    for (int c = 0; c < kClasses; ++c) {
      if (amount[c] <= 0) continue;
      const int plane = int(d.layer) * kClasses + c;
      carbon_[cur_][plane][i] += amount[c] * now;
      surface_carbon_[plane][i] += amount[c] * later;
      on_surface_[plane][t] = 1;
      inked_[plane][t] = 1;
      synced_[t] = 0;
    }
    wet_[t] = 1;
    surface_rows_[t] |= 1u << unsigned(y % kTile);
    agree_rows_[t] &= ~(1u << unsigned(y % kTile));
  }

  // Ink refilling (4.4.3): each step the paper takes `refill` of what is left on the surface,
  // and all of it once that is very little.
  void refill() {
    tbb::parallel_for(size_t(0), surface_rows_.size(), [&](size_t t) {
      if (!surface_rows_[t]) return;
      synced_[t] = 0;  // surface carbon sinks into this buffer's papels
      Traffic& traffic = traffic_[t];
      std::vector<uint8_t> plane_left(surface_carbon_.size(), 0);
      // Only the rows that may hold ink on the surface: the others are all zero, and the
      // work below would leave them as they are.
      const int x0 = int(t % tiles_x_) * kTile, y0 = int(t / tiles_x_) * kTile;
      const int w = tile_width(t);
      for (uint32_t rows = surface_rows_[t]; rows != 0; rows &= rows - 1) {
        const int r = std::countr_zero(rows);
        const size_t row = paper_.index(x0, y0 + r);
        agree_rows_[t] &= ~(1u << unsigned(r));          // its carbon sinks into this buffer only
        if (const uint32_t later = rows & (rows - 1)) {  // the next row this refills
          const size_t ahead = paper_.index(x0, y0 + std::countr_zero(later));
          prefetch_row_for_writing(water_[cur_].data() + ahead, w);
          prefetch_row_for_writing(surface_water_.data() + ahead, w);
          for (size_t plane = 0; plane < surface_carbon_.size(); ++plane)
            if (!surface_carbon_[plane].empty() && on_surface_[plane][t]) {
              prefetch_row_for_writing(surface_carbon_[plane].data() + ahead, w);
              prefetch_row_for_writing(carbon_[cur_][plane].data() + ahead, w);
            }
        }
        bool row_left = false;
        float* water = water_[cur_].data() + row;
        float* surface_water = surface_water_.data() + row;
        float share[kTile];
        int wet = 0;
        for (int x = 0; x < w; ++x) {
          const float sw = surface_water[x];
          share[x] = sw < 1e-4f ? 1.0f : refill_;
          water[x] += sw * share[x];
          surface_water[x] = sw * (1 - share[x]);
          wet += surface_water[x] > 0;
        }
        row_left = wet > 0;
        traffic.refill += uint32_t(w);
        for (size_t plane = 0; plane < surface_carbon_.size(); ++plane) {
          if (surface_carbon_[plane].empty() || !on_surface_[plane][t]) continue;
          traffic.refill_planes += uint32_t(w);
          float* surface = surface_carbon_[plane].data() + row;
          float* carbon = carbon_[cur_][plane].data() + row;
          int inked = 0;
          for (int x = 0; x < w; ++x) {
            const float c = surface[x] * share[x];
            carbon[x] += c;
            surface[x] -= c;
            inked += surface[x] > 0;
          }
          plane_left[plane] = plane_left[plane] || inked > 0;
          row_left = row_left || inked > 0;
        }
        if (!row_left) surface_rows_[t] &= ~(1u << unsigned(r));
      }
      // A plane with nothing left on this tile's surface is not looked at again.
      for (size_t plane = 0; plane < surface_carbon_.size(); ++plane) {
        if (!surface_carbon_[plane].empty() && on_surface_[plane][t] && !plane_left[plane])
          on_surface_[plane][t] = 0;
      }
      wet_[t] = 1;
    });
  }

  // One step: per tile, the out-flow fractions, then every papel gathers what flows in.
  void step() {
    // The tiles to run: the wet ones and their neighbours (which may receive water).
    for (size_t t = 0; t < ran_.size(); ++t) {
      ran_before_[t] = ran_[t];
      const int tx = int(t % tiles_x_), ty = int(t / tiles_x_);
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const int x = tx + dx, y = ty + dy;
          near = x >= 0 && y >= 0 && x < tiles_x_ && y < tiles_y_ && wet_[size_t(y) * tiles_x_ + x];
        }
      ran_[t] = near;
    }
    inked_next_.assign(carbon_[cur_].size() * wet_.size(), 0);
    for (size_t plane = 0; plane < carbon_[cur_].size(); ++plane) inked(int(plane));
    tbb::parallel_for(size_t(0), ran_.size(), [&](size_t t) {
      flowing_[t] = 0;
      if (ran_[t]) {
        flow_tile(t);
      } else {
        agree_rows_[t] = 0;
        if (ran_before_[t])
          copy_tile(t);  // a tile that stopped running: its other buffer is a step behind
      }
    });
    cur_ = 1 - cur_;
    for (size_t plane = 0; plane < carbon_[cur_].size(); ++plane)
      for (size_t t = 0; t < wet_.size(); ++t)
        inked_[plane][t] |= inked_next_[plane * wet_.size() + t];
    for (size_t t = 0; t < wet_.size(); ++t)
      if (ran_[t]) wet_[t] = tile_water_[t] > 0 || surface_rows_[t] != 0;
  }

  double water() const {
    double sum = 0;
    for (size_t t = 0; t < tile_water_.size(); ++t)
      if (ran_[t]) sum += tile_water_[t];
    return sum;
  }
  double take_evaporated() {
    double sum = 0;
    for (size_t t = 0; t < tile_evaporated_.size(); ++t)
      sum += tile_evaporated_[t], tile_evaporated_[t] = 0;
    return sum;
  }
  // Adds this step's traffic to the stats and starts the next step's count.
  void take_traffic(DiffusionStats& stats) {
    for (Traffic& t : traffic_) {
      stats.still_papel_updates += t.still, stats.carbon_plane_updates += t.carbon;
      stats.refill_papel_updates += t.refill, stats.refill_plane_updates += t.refill_planes;
      t = {};
    }
  }
  uint64_t papels_ran() const {
    uint64_t n = 0;
    for (size_t t = 0; t < ran_.size(); ++t)
      if (ran_[t]) n += uint64_t(tile_width(t)) * tile_height(t);
    return n;
  }
  // Whether any water moved this step: once none does, the carbon is where it will stay.
  bool flowed() const {
    for (uint8_t f : flowing_)
      if (f) return true;
    return false;
  }
  bool surface_left() const {
    for (uint32_t rows : surface_rows_)
      if (rows) return true;
    return false;
  }

  // The end: what is still on the surface sinks in where it is; the canvas gets the density
  // of each layer and the water left.
  void finish(Canvas& canvas, DiffusionStats& stats) {
    // Only the rows that may hold ink on the surface (the others hold none), a plane at a time.
    tbb::parallel_for(size_t(0), surface_rows_.size(), [&](size_t t) {  // tiles share no papel
      const int x0 = int(t % tiles_x_) * kTile, y0 = int(t / tiles_x_) * kTile;
      const int w = tile_width(t);
      auto sink = [&](float* paper, float* surface) {
        for (int x = 0; x < w; ++x) paper[x] += surface[x], surface[x] = 0;
      };
      for (uint32_t rows = surface_rows_[t]; rows != 0; rows &= rows - 1) {
        const size_t row = paper_.index(x0, y0 + std::countr_zero(rows));
        sink(water_[cur_].data() + row, surface_water_.data() + row);
        for (size_t plane = 0; plane < surface_carbon_.size(); ++plane)
          if (!surface_carbon_[plane].empty())
            sink(carbon_[cur_][plane].data() + row, surface_carbon_[plane].data() + row);
      }
      surface_rows_[t] = 0;
    });
    // What the canvas does not read goes before its planes are made, so they take pages this
    // process has used (which come back far quicker than fresh ones) and the peak is lower.
    for (std::vector<Plane>* planes : {&carbon_[1 - cur_], &surface_carbon_})
      for (Plane& plane : *planes) Plane().swap(plane);
    for (Plane* plane : {&water_[1 - cur_], &mx_[0], &mx_[1], &my_[0], &my_[1], &surface_water_})
      Plane().swap(*plane);
    const float inv_capacity = 1 / params_.capacity;
    // Rows in parallel, each row's sums kept apart and added in the order one thread would
    // (layer, size, row), so the totals are the same to the bit on any number of threads.
    std::vector<double> row_carbon(size_t(layers_) * kClasses * size_t(H_), 0.0);
    for (int l = 0; l < layers_; ++l) {
      Grid<float> density(W_, H_, 0.0f);
      tbb::parallel_for(0, H_, [&](int y) {
        float* dst = density.row(y);
        for (int c = 0; c < kClasses; ++c) {
          const auto& plane = carbon_[cur_][l * kClasses + c];
          if (plane.empty()) continue;
          const float* src = plane.data() + paper_.index(0, y);
          double row = 0;
          for (int x = 0; x < W_; ++x) dst[x] += src[x] * inv_capacity, row += src[x];
          row_carbon[(size_t(l) * kClasses + c) * H_ + y] = row;
        }
      });
      canvas.set_layer(l, std::move(density));
    }
    double carbon = 0, water = 0;
    for (double row : row_carbon) carbon += row;
    Grid<float> left(W_, H_, 0.0f);
    std::vector<double> row_water(size_t(H_), 0.0);
    tbb::parallel_for(0, H_, [&](int y) {
      const float* src = water_[cur_].data() + paper_.index(0, y);
      double row = 0;
      for (int x = 0; x < W_; ++x) left.row(y)[x] = src[x], row += src[x];
      row_water[size_t(y)] = row;
    });
    for (double row : row_water) water += row;
    canvas.set_water(std::move(left));
    stats.carbon_out = carbon;
    stats.water_left = water;
  }

 private:
  // A papel grid of zeros: one made ahead when there is one, else fresh pages.
  Plane new_plane() {
    const size_t n = paper_.grid_size();
    if (ahead_)
      if (Plane p = ahead_->take(n); !p.empty()) return p;
    return Plane(n);
  }

  size_t tile_of(int x, int y) const { return size_t(y / kTile) * tiles_x_ + size_t(x / kTile); }
  int tile_width(size_t t) const { return std::min(kTile, W_ - int(t % tiles_x_) * kTile); }
  int tile_height(size_t t) const { return std::min(kTile, H_ - int(t / tiles_x_) * kTile); }

  // The flow fractions of one tile and the papels around it, worked out where they are used
  // so they never travel through memory: [direction][local papel]. Local column lx is paper
  // column x0 - 1 + lx: a one-papel halo, and rows as wide as a whole number of lanes.
  static constexpr int kLocal = kTile + 4;
  static_assert(kLocal % lanes::kWidth == 0 && kLocal >= kTile + 2);
  struct TileFlows {
    float flow[8][kLocal * kLocal];           // fraction of the water leaving towards k
    float mobile[kClasses][kLocal * kLocal];  // the carbon share of that size that goes along
    bool any_mobile[kClasses];                // anywhere in the tile or its halo
    bool flowing;                             // any of the tile's own papels sends water
  };

  // Eqs. 4.2-4.4, 4.6 and R_k for tile t's papels and the ring around them: how much of each
  // papel's water leaves towards each neighbour, as fractions of its water, and which carbon
  // sizes go with it. Papels off the paper send nothing. Worked a row at a time, eight or four
  // papels at once, every quantity for every papel and then chosen, with no branches; what a
  // condition rules out is never used. (Lanes past the paper's edge read the grids' slack.)
  TSUN_INLINE void tile_flows(size_t t, TileFlows& f) const {
    const int x0 = int(t % tiles_x_) * kTile, y0 = int(t / tiles_x_) * kTile;
    const int w = tile_width(t), h = tile_height(t);
    const float* water = water_[cur_].data();
    const float* mxs = mx_[cur_].data();
    const float* mys = my_[cur_].data();
    const float a1 = params_.gradient_weight, a4 = params_.inertia_weight;
    const float mass_filter = params_.mass_filter, stickiness = params_.stickiness;
    // The local columns on the paper: lo..hi-1.
    const int lo = x0 == 0 ? 1 : 0, hi = std::min(w + 2, W_ - x0 + 1);
    f.flowing = false;
    for (int c = 0; c < kClasses; ++c) f.any_mobile[c] = false;
    // Whether the next row holds no water, worked out a row ahead (to prefetch its paper where
    // it is wet) and read when its turn comes.
    bool next_dry = true;
    for (int ly = 0; ly < h + 2; ++ly) {
      const int y = y0 - 1 + ly;
      const size_t j0 = size_t(ly) * kLocal;
      const bool known_dry = next_dry;
      // Ahead: the water and momentum two rows on, and the paper one row on where it is wet.
      if (ly + 2 < h + 2 && y + 2 < H_) {
        const size_t ahead = paper_.index(x0 - 1, y + 2);
        for (const float* plane : {water, mxs, mys}) prefetch_row(plane + ahead, kLocal);
      }
      next_dry = !(ly + 1 < h + 2 && y + 1 >= 0 && y + 1 < H_) ||
                 dry(water + paper_.index(x0 - 1, y + 1), kLocal);
      if (!next_dry) {
        const size_t next_row = paper_.index(x0 - 1, y + 1);
        for (const float* plane : {paper_.hole.data(), paper_.absorbency.data()})
          prefetch_row(plane + next_row, kLocal);
        for (const auto& plane : paper_.pull) prefetch_row(plane.data() + next_row, kLocal);
      }
      // The row's papels outside lanes [m0, m1) send nothing and carry no carbon.
      auto send_nothing_outside = [&](int m0, int m1) TSUN_INLINE_LAMBDA {
        for (float* plane : f.flow)
          zero_floats(plane + j0, m0), zero_floats(plane + j0 + m1, kLocal - m1);
        for (float* plane : f.mobile)
          zero_floats(plane + j0, m0), zero_floats(plane + j0 + m1, kLocal - m1);
      };
      if (y < 0 || y >= H_) {
        send_nothing_outside(0, 0);
        continue;
      }
      const size_t i0 = paper_.index(x0 - 1, y);
      // A row without water sends nothing (thin strokes leave most rows of a tile dry). Every
      // row on the paper but the first was looked at a row ahead.
      if (ly == 0 ? dry(water + i0, kLocal) : known_dry) {
        send_nothing_outside(0, 0);
        continue;
      }
      // Only a papel with water can send (free water is what it holds beyond what the paper
      // keeps, which is never negative): the lanes from the first to the last are worked out,
      // the others send nothing, as the work would have found.
      // Four papels at a time: only the first and last lanes of four with water are needed.
      int m0 = kLocal, m1 = 0;
      for (int m = 0; m < kLocal; m += lanes::kWidth)
        if (lanes::any(lanes::load(water + i0 + size_t(m)) != 0))
          m0 = std::min(m0, m), m1 = m + lanes::kWidth;
      send_nothing_outside(m0, m1);
      // The four factors, per neighbour: eq. 4.4's u(W_c - W_k), and the inertia.
      float g[8][kLocal], in[8][kLocal];
      for (int k = 0; k < 8; ++k) {
        const float* wk = water + long(i0) + offset_[k];
        const float dx = float(kNeighbourDx[k]), dy = float(kNeighbourDy[k]);
        for (int m = m0; m < m1; ++m) {
          g[k][m] = std::max(0.0f, water[i0 + m] - wk[m]);
          in[k][m] = std::max(0.0f, (mxs[i0 + m] * dx + mys[i0 + m] * dy) * kInvLength[k]);
        }
      }
      // Nothing leaves the paper.
      auto off_paper = [&](int lx) {
        const int x = x0 - 1 + lx;
        for (int k = 0; k < 8; ++k) {
          const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
          if (nx < 0 || ny < 0 || nx >= W_ || ny >= H_) g[k][lx] = in[k][lx] = 0;
        }
      };
      if (y == 0 || y == H_ - 1) {
        for (int lx = lo; lx < hi; ++lx) off_paper(lx);
      } else {
        if (x0 == 0) off_paper(1);
        if (x0 - 1 + hi == W_) off_paper(hi - 1);
      }
      float gsum[kLocal], isum[kLocal];
      for (int m = m0; m < m1; ++m) {
        float gs = 0, is = 0;
        for (int k = 0; k < 8; ++k) gs += g[k][m], is += in[k][m];
        gsum[m] = gs, isum[m] = is;
      }
      // Eq. 4.2's share K of the water that can go, split by R_k's weights between two
      // flows. The gradient's (alpha1 G_k) goes downhill, and no more of it than would level
      // the papel with its drier neighbours (Fig 4.4: between equally wet papels it stops),
      // or it overshoots and the water rings from papel to papel. The rest (alpha2 A_k +
      // alpha3 m_k + alpha4 I_k: capillary pull along the fibres, towards absorbent papels,
      // and inertia) draws on all the free water, so the paper's grain shapes the spread.
      bool sending = false;
      auto flows_at = [&](auto width, int m) {
        using L = decltype(width);
        using F = typename L::F;
        using I = typename L::I;
        const F none{};
        const size_t i = i0 + size_t(m);
        const I lane = L::index(m);
        const I on_paper = (lane >= lo) & (lane < hi);
        // What the paper holds and passes on follows from its absorbency (paper_sheet.h).
        const F absorbency = load_lanes<F>(paper_.absorbency.data() + i);
        const F wc = load_lanes<F>(water + i), free = wc - water_held(params_, absorbency);
        const F gs = load_lanes<F>(gsum + m), is = load_lanes<F>(isum + m);
        F pulls = none;  // the eight in order of k
        for (int k = 0; k < 8; ++k) pulls = pulls + load_lanes<F>(paper_.pull[k].data() + i);
        const F pull_sum = pulls + (is > 0 ? none + a4 : none);
        const F total = a1 + pull_sum;
        const I downhill = gs > 0, pulled = pull_sum > 0;
        const I sends = on_paper & (free > 0) & (total > 0) & (downhill | pulled);
        const F K = out_rate(params_, absorbency);
        const F most = gs / 4 < free ? gs / 4 : free;  // min(free, gs / 4), as lanes::vmin
        const F down = (sends & downhill) ? K * (a1 / total) * most : none;
        const F drawn = sends ? K * (pull_sum / total) * free : none;
        const F gshare = downhill ? down / (gs * wc) : none;
        const F pshare = (sends & pulled) ? drawn / (pull_sum * wc) : none;
        const F ishare = is > 0 ? a4 / is : none;
        for (int k = 0; k < 8; ++k) {
          const F pull = load_lanes<F>(paper_.pull[k].data() + i);
          const F flow = gshare * load_lanes<F>(g[k] + m) +
                         pshare * (pull + ishare * load_lanes<F>(in[k] + m));
          store_lanes(f.flow[k] + j0 + m, sends ? flow : none);
        }
        // The filters of 4.2.2: a particle larger than the holes stays; one heavier than
        // T_p = mass_filter * out-flow / hole^2 (eq. 4.3) stays. What moves of the carbon
        // that may: the fibres catch some on the way (4.1).
        const F hole = load_lanes<F>(paper_.hole.data() + i);
        const F threshold = mass_filter * (down + drawn) / (hole * hole);
        const F carry = 1 - stickiness * absorbency;
        for (int c = 0; c < kClasses; ++c) {
          const I moves = sends & (kDiameter[c] <= hole) & (kMass[c] <= threshold);
          store_lanes(f.mobile[c] + j0 + m, moves ? carry : none);
          f.any_mobile[c] = f.any_mobile[c] || L::any(moves);
        }
        sending = sending || L::any(sends & (lane >= 1) & (lane <= w));
      };
      int m = m0;
      for (; m + EightLanes::kWidth <= m1; m += EightLanes::kWidth) flows_at(EightLanes{}, m);
      for (; m < m1; m += FourLanes::kWidth) flows_at(FourLanes{}, m);
      f.flowing = f.flowing || (ly >= 1 && ly <= h && sending);
    }
  }

  // One step of tile t: the flows, then every papel gathers from its eight neighbours, loses
  // what it sent, evaporates; the carbon goes with the water.
  TSUN_AVX2_CLONES void flow_tile(size_t t) {
    // The carbon planes that can be non-zero here: held by this tile or a neighbour.
    std::vector<uint8_t> planes(carbon_[cur_].size(), 0);
    const int tx = int(t % tiles_x_), ty = int(t / tiles_x_);
    for (size_t plane = 0; plane < planes.size(); ++plane) {
      if (plane >= inked_.size() || inked_[plane].empty()) continue;
      for (int dy = -1; dy <= 1 && !planes[plane]; ++dy)
        for (int dx = -1; dx <= 1 && !planes[plane]; ++dx) {
          const int x = tx + dx, y = ty + dy;
          planes[plane] = x >= 0 && y >= 0 && x < tiles_x_ && y < tiles_y_ &&
                          inked_[plane][size_t(y) * tiles_x_ + x];
        }
      if (planes[plane]) inked_next_[plane * wet_.size() + t] = 1;
    }
    if (still_tiles_ && still(t)) {
      agree_rows_[t] = 0;
      still_tile(t, planes);
      return;
    }
    synced_[t] = 0;
    TileFlows f;
    tile_flows(t, f);
    flowing_[t] = f.flowing;
    const int next = 1 - cur_;
    const Plane& water = water_[cur_];
    float* water_next = water_[next].data();
    float* mx_next = mx_[next].data();
    float* my_next = my_[next].data();
    const int x0 = int(t % tiles_x_) * kTile, y0 = int(t / tiles_x_) * kTile;
    const int w = tile_width(t);
    long local_offset[8];
    for (int k = 0; k < 8; ++k) local_offset[k] = long(kNeighbourDy[k]) * kLocal + kNeighbourDx[k];
    double tile_water = 0, tile_evaporated = 0;
    float sent[kTile];
    // The particle sizes with a plane here, and how many planes (for the traffic count).
    bool used[kClasses] = {};
    uint32_t carbon_planes = 0;
    for (size_t plane = 0; plane < planes.size(); ++plane)
      if (planes[plane] && !carbon_[cur_][plane].empty())
        used[plane % kClasses] = true, ++carbon_planes;
    traffic_[t].carbon += carbon_planes * uint32_t(w * tile_height(t));
    // The rows whose carbon both buffers hold alike, as the last step left them: valid only for
    // the same planes.
    uint64_t plane_bits = 0;
    for (size_t plane = 0; plane < planes.size() && plane < 64; ++plane)
      plane_bits |= uint64_t(planes[plane] && !carbon_[cur_][plane].empty()) << plane;
    if (planes.size() > 64 || plane_bits != agree_planes_[t]) agree_rows_[t] = 0;
    agree_planes_[t] = plane_bits;
    const uint32_t agreed = agree_rows_[t];
    uint32_t agree = 0;
    for (int y = y0; y < y0 + tile_height(t); ++y) {
      const size_t row = paper_.index(x0, y);
      const size_t local_row = size_t(y - y0 + 1) * kLocal + 1;
      // No water in this row or around it: no flow in or out, the carbon stays, and what the
      // full work below would give is known.
      if (dry(water.data() + row - S_ - 1, w + 2) && dry(water.data() + row - 1, w + 2) &&
          dry(water.data() + row + S_ - 1, w + 2)) {
        zero_floats(water_next + row, w);
        zero_floats(mx_next + row, w);
        zero_floats(my_next + row, w);
        const uint32_t bit = 1u << unsigned(y - y0);
        agree |= bit;
        // A row dry in the last step too already has this carbon in the other buffer (that
        // step copied it there, and nothing has been laid or refilled on it since).
        if (agreed & bit) {
          traffic_[t].carbon -= carbon_planes * uint32_t(w);
          continue;
        }
        for (size_t plane = 0; plane < carbon_[cur_].size(); ++plane) {
          const Plane& c = carbon_[cur_][plane];
          if (c.empty() || !planes[plane]) continue;
          std::memcpy(carbon_[next][plane].data() + row, c.data() + row, sizeof(float) * size_t(w));
        }
        continue;
      }
      // The carbon of the row after the next, which the next row reads around it, and the
      // next row of what this step writes.
      if (y + 2 <= std::min(y0 + tile_height(t), H_))
        for (size_t plane = 0; plane < carbon_[cur_].size(); ++plane)
          if (planes[plane] && !carbon_[cur_][plane].empty()) {
            prefetch_row(carbon_[cur_][plane].data() + row + 2 * S_, w);
            prefetch_row_for_writing(carbon_[next][plane].data() + row + S_, w);
          }
      if (y + 1 < y0 + tile_height(t))
        for (float* plane : {water_next, mx_next, my_next})
          prefetch_row_for_writing(plane + row + S_, w);
      for (int x = 0; x < w; ++x) {
        float s = 0;
        for (int k = 0; k < 8; ++k) s += f.flow[k][local_row + x];
        sent[x] = s;
      }
      // From the neighbour in direction k, its flow in the opposite direction, (k + 4) % 8,
      // summed in the order of k for every papel.
      float in[kTile], mx[kTile], my[kTile];  // every papel's is stored below
      if (w == kTile && whole_rows_) {  // the loop below with its sums in registers, 8 at once
        constexpr int kV = kTile / 8;
        f8 in8[kV] = {}, mx8[kV] = {}, my8[kV] = {};
        for (int k = 0; k < 8; ++k) {
          const float* wk = water.data() + long(row) + offset_[k];
          const float* fk = f.flow[(k + 4) & 7] + long(local_row) + local_offset[k];
          const float dx = float(kNeighbourDx[k]), dy = float(kNeighbourDy[k]);
          for (int j = 0; j < kV; ++j) {
            const f8 flow = load_lanes<f8>(wk + 8 * j) * load_lanes<f8>(fk + 8 * j);
            in8[j] += flow;
            mx8[j] -= flow * dx * kInvLength[k];
            my8[j] -= flow * dy * kInvLength[k];
          }
        }
        for (int j = 0; j < kV; ++j)
          store_lanes(in + 8 * j, in8[j]), store_lanes(mx + 8 * j, mx8[j]),
              store_lanes(my + 8 * j, my8[j]);
      } else {
        zero_floats(in, w), zero_floats(mx, w), zero_floats(my, w);
        for (int k = 0; k < 8; ++k) {
          const float* wk = water.data() + long(row) + offset_[k];
          const float* fk = f.flow[(k + 4) & 7] + long(local_row) + local_offset[k];
          const float dx = float(kNeighbourDx[k]), dy = float(kNeighbourDy[k]);
          for (int x = 0; x < w; ++x) {
            const float flow = wk[x] * fk[x];
            in[x] += flow;
            mx[x] -= flow * dx * kInvLength[k];
            my[x] -= flow * dy * kInvLength[k];
          }
        }
      }
      float evaporated[kTile];
      {
        using lanes::f4, lanes::load, lanes::select, lanes::splat, lanes::store;
        const float* wc = water.data() + row;
        int x = 0;
        for (; x + lanes::kWidth <= w; x += lanes::kWidth) {  // the loop below, four at once
          f4 wn = load(wc + x) * (1 - load(sent + x)) + load(in + x);
          f4 e = evaporation_ * wn;
          wn = wn - e;
          const auto gone = wn < kDry;
          e = select(gone, e + wn, e), wn = select(gone, splat(0), wn);
          store(water_next + row + x, wn), store(evaporated + x, e);
        }
        for (; x < w; ++x) {
          float wn = wc[x] * (1 - sent[x]) + in[x];
          float e = evaporation_ * wn;
          wn -= e;
          if (wn < kDry) e += wn, wn = 0;
          water_next[row + x] = wn, evaporated[x] = e;
        }
        std::memcpy(mx_next + row, mx, sizeof(float) * size_t(w));
        std::memcpy(my_next + row, my, sizeof(float) * size_t(w));
      }
      tile_water = add_in_order(tile_water, water_next + row, w);
      tile_evaporated = add_in_order(tile_evaporated, evaporated, w);
      // Per particle size, the share of each neighbour's carbon that flows in (its flow
      // towards us times its mobility), worked out once for all the layers.
      float share[kClasses][8][kTile], keep[kClasses][kTile];
      for (int cls = 0; cls < kClasses; ++cls) {
        if (!used[cls] || !f.any_mobile[cls]) continue;
        const float* mobile = f.mobile[cls];
        for (int k = 0; k < 8; ++k) {
          const float* flow = f.flow[(k + 4) & 7];
          for (int x = 0; x < w; ++x) {
            const size_t q = size_t(long(local_row) + x + local_offset[k]);
            share[cls][k][x] = mobile[q] * flow[q];
          }
        }
        for (int x = 0; x < w; ++x) keep[cls][x] = 1 - sent[x] * mobile[local_row + size_t(x)];
      }
      for (size_t plane = 0; plane < carbon_[cur_].size(); ++plane) {
        const Plane& c = carbon_[cur_][plane];
        if (c.empty() || !planes[plane]) continue;
        const int cls = int(plane % kClasses);
        float* c_next = carbon_[next][plane].data();
        // A particle size that cannot move anywhere around this tile just stays.
        if (!f.any_mobile[cls]) {
          std::memcpy(c_next + row, c.data() + row, sizeof(float) * size_t(w));
          continue;
        }
        const float* cc = c.data() + row;
        if (w == kTile && whole_rows_) {  // the loop below with its sums in registers, 8 at once
          f8 in[kTile / 8] = {};
          for (int k = 0; k < 8; ++k) {
            const float* ck = cc + offset_[k];
            for (int j = 0; j < kTile / 8; ++j)
              in[j] += load_lanes<f8>(ck + 8 * j) * load_lanes<f8>(share[cls][k] + 8 * j);
          }
          for (int j = 0; j < kTile / 8; ++j)
            store_lanes(c_next + row + 8 * j,
                        load_lanes<f8>(cc + 8 * j) * load_lanes<f8>(keep[cls] + 8 * j) + in[j]);
          continue;
        }
        float in[kTile] = {};
        for (int k = 0; k < 8; ++k) {
          const float* ck = cc + offset_[k];
          for (int x = 0; x < w; ++x) in[x] += ck[x] * share[cls][k][x];
        }
        for (int x = 0; x < w; ++x) c_next[row + x] = cc[x] * keep[cls][x] + in[x];
      }
    }
    agree_rows_[t] = agree;
    tile_water_[t] = tile_water;
    tile_evaporated_[t] += tile_evaporated;
  }

  // Whether no papel of tile t or of the ring around it holds more water than the paper keeps
  // (eq. 4.2's free water): then none sends any, and the step only evaporates.
  TSUN_INLINE bool still(size_t t) const {
    const int x0 = int(t % tiles_x_) * kTile, y0 = int(t / tiles_x_) * kTile;
    const int w = tile_width(t), h = tile_height(t);
    const int lo = x0 == 0 ? 1 : 0, hi = std::min(w + 2, W_ - x0 + 1);
    const float* water = water_[cur_].data();
    const float* absorbency = paper_.absorbency.data();
    for (int ly = 0; ly < h + 2; ++ly) {
      const int y = y0 - 1 + ly;
      if (y < 0 || y >= H_) continue;
      const size_t i0 = paper_.index(x0 - 1, y);
      int free = 0;
      for (int m = lo; m < hi; ++m) free += water[i0 + m] > water_held(params_, absorbency[i0 + m]);
      if (free) return false;  // a flowing tile mostly shows it in its first rows
    }
    return true;
  }

  // flow_tile() of a still tile, with what its flows would be (all zero) put in: the water
  // evaporates, nothing moves (in exact arithmetic and in floats: w * (1 - 0) + 0 is w, and
  // c * 1 + 0 is c). Its carbon is copied to the other buffer, unless the buffers already
  // agree (a still tile that nothing has laid or refilled since its last still step).
  TSUN_INLINE void still_tile(size_t t, const std::vector<uint8_t>& planes) {
    const int next = 1 - cur_;
    const float* water = water_[cur_].data();
    float* water_next = water_[next].data();
    double tile_water = 0, tile_evaporated = 0;
    for_rows(t, [&](size_t row, int w) TSUN_INLINE_LAMBDA {
      for (int x = 0; x < w; ++x) {
        const size_t i = row + size_t(x);
        float wn = water[i];
        float e = evaporation_ * wn;
        wn -= e;
        if (wn < kDry) e += wn, wn = 0;
        water_next[i] = wn;
        tile_water += wn, tile_evaporated += e;
      }
      zero_floats(mx_[next].data() + row, w);
      zero_floats(my_[next].data() + row, w);
      traffic_[t].still += uint32_t(w);
      if (synced_[t]) return;
      for (size_t plane = 0; plane < planes.size(); ++plane) {
        const Plane& c = carbon_[cur_][plane];
        if (c.empty() || !planes[plane]) continue;
        std::memcpy(carbon_[next][plane].data() + row, c.data() + row, sizeof(float) * size_t(w));
        traffic_[t].carbon += uint32_t(w);
      }
    });
    synced_[t] = 1;
    tile_water_[t] = tile_water;
    tile_evaporated_[t] += tile_evaporated;
  }

  void copy_tile(size_t t) {
    const int next = 1 - cur_;
    auto copy = [&](const Plane& from, Plane& to) {
      for_rows(t, [&](size_t row, int w) {
        std::memcpy(to.data() + row, from.data() + row, sizeof(float) * size_t(w));
      });
    };
    copy(water_[cur_], water_[next]);
    copy(mx_[cur_], mx_[next]);
    copy(my_[cur_], my_[next]);
    for (size_t plane = 0; plane < carbon_[cur_].size(); ++plane)
      if (!carbon_[cur_][plane].empty() && plane < inked_.size() && !inked_[plane].empty() &&
          inked_[plane][t])
        copy(carbon_[cur_][plane], carbon_[next][plane]);
  }

  // Asks the memory for the n + 2 papels around p[0 .. n) before they are read. The rows of a
  // tile lie a whole row of the sheet apart, each in its own 4 KiB page, where the hardware's
  // own prefetch does not follow; a hint, so it changes nothing but when the lines arrive.
  TSUN_INLINE static void prefetch_row(const float* p, int n) {
    constexpr int kLine = 64 / sizeof(float);
    for (int i = -1; i < n + 1; i += kLine) __builtin_prefetch(p + i);
    __builtin_prefetch(p + n);
  }

  TSUN_INLINE static void prefetch_row_for_writing(float* p, int n) {
    constexpr int kLine = 64 / sizeof(float);
    for (int i = 0; i < n; i += kLine) __builtin_prefetch(p + i, 1);
    __builtin_prefetch(p + n - 1, 1);
  }

  // Whether n papels from p hold no water.
  TSUN_INLINE static bool dry(const float* p, int n) {
    int wet = 0;
    for (int i = 0; i < n; ++i) wet += p[i] != 0;
    return wet == 0;
  }

  template <typename F>
  TSUN_INLINE void for_rows(size_t t, F&& f) const {
    const int x0 = int(t % tiles_x_) * kTile, y0 = int(t / tiles_x_) * kTile;
    for (int y = y0; y < y0 + tile_height(t); ++y) f(paper_.index(x0, y), tile_width(t));
  }

  PlanesAhead* ahead_;
  const PaperSheet& paper_;
  const PaperParams& params_;
  const int W_, H_, S_, layers_, tiles_x_, tiles_y_;
  float evaporation_ = 0, refill_ = 0;  // per simulated step
  bool still_tiles_ = true, whole_rows_ = true;
  long offset_[8];  // index step to each neighbour in the bordered grids
  int cur_ = 0;
  Plane water_[2], mx_[2], my_[2];
  std::vector<Plane> carbon_[2];  // [buffer][layer * kClasses + size]
  Plane surface_water_;
  std::vector<Plane> surface_carbon_;
  std::vector<std::vector<uint8_t>> on_surface_;  // [plane][tile]: surface carbon may be there
  std::vector<uint8_t> wet_, flowing_, ran_, ran_before_;
  // Per tile: bit r, row r may hold ink on the surface (none: the tile has none there).
  std::vector<uint32_t> surface_rows_;
  // Per tile: bit r, row r's carbon is the same in both buffers (a dry row copied in the last
  // step, laid or refilled on nothing since), for the carbon planes of agree_planes_ (bit p,
  // plane p; the rows agree on those only).
  std::vector<uint32_t> agree_rows_;
  std::vector<uint64_t> agree_planes_;
  static_assert(kTile <= 32, "a tile's rows are the bits of a uint32_t");
  // Per tile: both buffers hold the same carbon (set by a still step that copied it; cleared
  // by a step that moved it, and by ink laid or refilled there).
  std::vector<uint8_t> synced_;
  // Per tile, this step's papel updates by kind (DiffusionStats' traffic figures).
  struct Traffic {
    uint32_t still = 0, carbon = 0, refill = 0, refill_planes = 0;
  };
  std::vector<Traffic> traffic_;
  std::vector<double> tile_water_, tile_evaporated_;
  std::vector<std::vector<uint8_t>> inked_;  // [plane][tile]
  std::vector<uint8_t> inked_next_;          // [plane * tiles + tile], this step's
};

}  // namespace

PlanesAhead::PlanesAhead(int width, int height, int count)
    : papels_(PaperSheet::grid_size_for(width, height)) {
  making_ = std::async(std::launch::async, [n = papels_, count] {
    std::vector<Plane> planes;
    planes.reserve(size_t(count));
    for (int i = 0; i < count; ++i) {
      Plane& p = planes.emplace_back(n);
      volatile float* page = p.data();  // a zero written on each 4 KiB page
      for (size_t j = 0; j < n; j += 4096 / sizeof(float)) page[j] = 0.0f;
    }
    return planes;
  });
}

Plane PlanesAhead::take(size_t papels) {
  if (making_.valid()) made_ = making_.get();
  if (papels != papels_ || made_.empty()) return {};
  Plane p = std::move(made_.back());
  made_.pop_back();
  return p;
}

void PlanesAhead::free_rest() {
  if (making_.valid()) making_.get();
  std::vector<Plane>().swap(made_);
}

int planes_diffused(int layers) {
  // Water, momentum (x and y) and carbon double-buffered, the surface's water and carbon.
  return 7 + 3 * kClasses * layers;
}

TiledDeposits::TiledDeposits(int width, int height)
    : width(width), height(height), tiles_x((width + kTile - 1) / kTile) {
  tiles.resize(size_t(tiles_x) * size_t((height + kTile - 1) / kTile));
}

size_t TiledDeposits::tile_of(uint32_t papel) const {
  const uint32_t x = papel % uint32_t(width), y = papel / uint32_t(width);
  return size_t(y / kTile) * size_t(tiles_x) + x / kTile;
}

size_t TiledDeposits::size() const {
  size_t n = 0;
  for (const auto& t : tiles) n += t.size();
  return n;
}

std::vector<InkDeposit> TiledDeposits::flat() const {
  std::vector<InkDeposit> all;
  all.reserve(size());
  for (const auto& t : tiles) all.insert(all.end(), t.begin(), t.end());
  return all;
}

DiffusionStats diffuse(const PaperSheet& paper, const PaperParams& params,
                       const DiffusionSettings& settings, const std::vector<InkDeposit>& deposits,
                       Canvas& canvas, PlanesAhead* ahead) {
  TiledDeposits tiled(paper.width, paper.height);
  for (const InkDeposit& d : deposits) tiled.add(d);
  return diffuse(paper, params, settings, std::move(tiled), canvas, ahead);
}

DiffusionStats diffuse(const PaperSheet& paper, const PaperParams& params,
                       const DiffusionSettings& settings, TiledDeposits deposits, Canvas& canvas,
                       PlanesAhead* ahead) {
  static_assert(TiledDeposits::kTile % kTile == 0, "a deposit tile holds whole diffusion tiles");
  if (deposits.width != paper.width || deposits.height != paper.height)
    throw std::logic_error("diffuse: the deposits are for a sheet of another size");
  DiffusionStats stats;
  std::vector<std::vector<InkDeposit>>& tiles = deposits.tiles;
  // Each tile's deposits by step, keeping their painted order within a step.
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t t) {
    std::stable_sort(tiles[t].begin(), tiles[t].end(),
                     [](const InkDeposit& a, const InkDeposit& b) { return a.step < b.step; });
    tiles[t].shrink_to_fit();
  });
  InkFlow flow(paper, params, settings, int(canvas.layer_names().size()), ahead);
  std::vector<size_t> next(tiles.size(), 0), until(tiles.size(), 0);
  size_t left = deposits.size();
  std::vector<uint8_t> planes_used;
  // Lays every deposit not yet laid of the steps up to `step`. First, in one thread, step by
  // step and tile after tile (the order in which one list sorted by step would be laid), the
  // sums and the carbon planes they need; then the tiles in parallel. Adds the water laid to
  // `laid` when given.
  auto lay_until = [&](uint32_t step, double* laid) {
    for (size_t t = 0; t < tiles.size(); ++t) {
      size_t i = next[t];
      for (; i < tiles[t].size() && tiles[t][i].step <= step; ++i) {
        const InkDeposit& d = tiles[t][i];
        if (laid) *laid += d.water;
        stats.water_in += d.water;
        stats.carbon_in += double(d.fine) + d.coarse;
        const size_t plane = size_t(d.layer) * kClasses;
        if (planes_used.size() < plane + kClasses) planes_used.resize(plane + kClasses, 0);
        if (d.fine > 0 && !planes_used[plane]) flow.use_plane(int(plane)), planes_used[plane] = 1;
        if (d.coarse > 0 && !planes_used[plane + 1])
          flow.use_plane(int(plane + 1)), planes_used[plane + 1] = 1;
      }
      until[t] = i;
      left -= i - next[t];
    }
    tbb::parallel_for(size_t(0), tiles.size(), [&](size_t t) {
      for (size_t i = next[t]; i < until[t]; ++i) {
        assert(deposits.tile_of(tiles[t][i].papel) == t);
        flow.lay(tiles[t][i]);
      }
      next[t] = until[t];
    });
  };
  double laid_water = 0;
  int step = 0;
  // Simulated step n stands for the steps [n, n + 1) * time_step: the deposits of its first
  // half are laid at its start, those of its second half at the next one's (at time step 1,
  // each step's own).
  const double dt = settings.time_step;
  const int steps = int(std::ceil(settings.max_steps / dt));
  for (; step < steps; ++step) {
    lay_until(uint32_t(std::ceil((step + 0.5) * dt)) - 1, &laid_water);
    flow.refill();
    flow.step();
    stats.papel_updates += flow.papels_ran();
    flow.take_traffic(stats);
    stats.water_evaporated += flow.take_evaporated();
    const bool all_laid = left == 0 && !flow.surface_left();
    // Done when the water is nearly gone, or when none of it moves any more (what is left
    // only evaporates, and the carbon stays where it is).
    if (all_laid && (flow.water() <= settings.stop_water * laid_water || !flow.flowed())) {
      ++step;
      break;
    }
  }
  // Segments not yet laid when the steps ran out land as they are.
  lay_until(std::numeric_limits<uint32_t>::max(), nullptr);
  stats.steps = step;
  if (ahead) ahead->free_rest();
  flow.finish(canvas, stats);
  return stats;
}

}  // namespace tsun
