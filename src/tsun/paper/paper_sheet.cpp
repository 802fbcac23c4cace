#include "tsun/paper/paper_sheet.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tsun/core/random.h"

namespace tsun {
namespace {

enum PaperStream : uint64_t { kAbsorbency = 1, kBlotch = 2, kHole = 3, kFibre = 4, kFibreLine = 5 };

float white(uint64_t seed, uint64_t stream, int x, int y) {
  return float(random_uniform({seed, stream, uint64_t(uint32_t(x)), uint64_t(uint32_t(y))}));
}

// Where (x, y) falls among lattice points `scale` papels apart: the point below and left of it,
// and the smoothed fractions of the way to the next.
struct LatticeSpot {
  int ix, iy;
  float tx, ty;
};
LatticeSpot lattice_spot(float x, float y, float scale) {
  const float fx = x / scale, fy = y / scale;
  const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
  float tx = fx - float(ix), ty = fy - float(iy);
  tx = tx * tx * (3 - 2 * tx), ty = ty * ty * (3 - 2 * ty);
  return {ix, iy, tx, ty};
}
// The four lattice values around a spot (a at ix, iy; b right of it, c below, d below right),
// blended.
float blend(const LatticeSpot& l, float a, float b, float c, float d) {
  return (a + (b - a) * l.tx) + ((c + (d - c) * l.tx) - (a + (b - a) * l.tx)) * l.ty;
}

// Smooth value noise in [0, 1): random values on a lattice `scale` papels apart, blended.
float value_noise(uint64_t seed, uint64_t stream, float x, float y, float scale) {
  const LatticeSpot l = lattice_spot(x, y, scale);
  return blend(l, white(seed, stream, l.ix, l.iy), white(seed, stream, l.ix + 1, l.iy),
               white(seed, stream, l.ix, l.iy + 1), white(seed, stream, l.ix + 1, l.iy + 1));
}

// value_noise over a W x H sheet with its lattice values made once, each shared by the
// scale^2 papels around it rather than hashed again for each: the same values and the same
// blend, so the same noise to the bit. A lattice finer than the papels is not stored.
class NoiseLattice {
 public:
  NoiseLattice(uint64_t seed, uint64_t stream, float scale, int W, int H)
      : seed_(seed), stream_(stream), scale_(scale) {
    if (!(scale >= 1) || W <= 0 || H <= 0) return;
    // value_noise reads lattice points floor(x / scale) and the next, for x up to W - 1.
    columns_ = int(std::floor(float(W - 1) / scale)) + 2;
    const int rows = int(std::floor(float(H - 1) / scale)) + 2;
    values_.resize(size_t(columns_) * size_t(rows));
    tbb::parallel_for(0, rows, [&](int j) {
      for (int i = 0; i < columns_; ++i)
        values_[size_t(j) * columns_ + i] = white(seed, stream, i, j);
    });
  }
  float at(int x, int y) const {
    if (values_.empty()) return value_noise(seed_, stream_, float(x), float(y), scale_);
    const LatticeSpot l = lattice_spot(float(x), float(y), scale_);
    const float* row = &values_[size_t(l.iy) * columns_ + l.ix];
    return blend(l, row[0], row[1], row[columns_], row[columns_ + 1]);
  }

 private:
  uint64_t seed_, stream_;
  float scale_;
  int columns_ = 0;
  std::vector<float> values_;
};

// Random fibres (Hsuan paper): straight segments scattered over the sheet, each cell of
// `cell` papels holding `count` of them, made once per cell and then found per papel by
// looking at the cells around it.
struct Fibre {
  float fx, fy, angle, half, dx, dy;  // centre, direction, half length
};
struct FibreCells {
  float cell = 0, length = 0;
  int count = 0, reach = 0;  // fibres per cell; cells a fibre can reach across
  int x0 = 0, y0 = 0, columns = 0, rows = 0;
  std::vector<Fibre> fibres;  // [row][column][count]

  FibreCells(uint64_t seed, int W, int H, float cell_, int count_, float length_)
      : cell(cell_), length(length_), count(count_), reach(int(std::ceil(length_ / cell_))) {
    x0 = -reach, y0 = -reach;
    columns = int(std::floor(float(W - 1) / cell)) + 2 * reach + 1;
    rows = int(std::floor(float(H - 1) / cell)) + 2 * reach + 1;
    fibres.resize(size_t(columns) * rows * count);
    tbb::parallel_for(0, rows, [&](int r) {
      const int j = y0 + r;
      for (int c = 0; c < columns; ++c) {
        const int i = x0 + c;
        for (int f = 0; f < count; ++f) {
          auto u = [&](uint64_t k) {
            return float(random_uniform(
                {seed, kFibreLine, uint64_t(uint32_t(i)), uint64_t(uint32_t(j)), uint64_t(f), k}));
          };
          Fibre& fib = fibres[(size_t(r) * columns + c) * count + f];
          fib.fx = (i + u(0)) * cell, fib.fy = (j + u(1)) * cell;
          fib.angle = std::numbers::pi_v<float> * u(2);
          fib.half = 0.5f * length * (0.5f + u(3));
          fib.dx = std::cos(fib.angle), fib.dy = std::sin(fib.angle);
        }
      }
    });
  }
};

struct FibreHit {
  float strength = 0;  // 1 on the fibre's axis, 0 from 0.75 papel away
  float angle = 0;
};
FibreHit nearest_fibre(const FibreCells& cells, int x, int y) {
  FibreHit best;
  const int cx = int(std::floor(x / cells.cell)), cy = int(std::floor(y / cells.cell));
  const float px = x + 0.5f, py = y + 0.5f;
  for (int j = cy - cells.reach; j <= cy + cells.reach; ++j)
    for (int i = cx - cells.reach; i <= cx + cells.reach; ++i) {
      const Fibre* fib =
          &cells
               .fibres[(size_t(j - cells.y0) * cells.columns + size_t(i - cells.x0)) * cells.count];
      for (int f = 0; f < cells.count; ++f, ++fib) {
        const float along =
            std::clamp((px - fib->fx) * fib->dx + (py - fib->fy) * fib->dy, -fib->half, fib->half);
        const float ex = px - (fib->fx + along * fib->dx), ey = py - (fib->fy + along * fib->dy);
        // 0.75 papel away or more the strength is 0 or less, and never the best: sqrt is
        // exact at 0.5625 and monotonic, so skipping these changes nothing.
        const float d2 = ex * ex + ey * ey;
        if (d2 >= 0.5625f) continue;
        const float strength = 1 - std::sqrt(d2) / 0.75f;
        if (strength > best.strength) best = {strength, fib->angle};
      }
    }
  return best;
}

}  // namespace

PaperSheet make_paper(const PaperParams& pp, int W, int H, uint64_t seed) {
  PaperSheet p;
  p.width = W, p.height = H, p.stride = PaperSheet::stride_for(W);
  const size_t n = p.grid_size();
  p.absorbency.resize(n);
  p.hole.resize(n);
  for (auto& plane : p.pull) plane.resize(n);

  // Where random fibres lie: more absorbent, and the direction water follows there.
  const bool lines = pp.fibres == FibreLayout::Random && pp.fibre_density > 0;
  const float cell = std::max(8.0f, pp.fibre_length);
  const int per_cell = std::max(1, int(std::lround(pp.fibre_density * cell * cell / 100)));
  std::vector<FibreHit> fibre(lines ? size_t(W) * H : 0);
  if (lines) {
    const FibreCells cells(seed, W, H, cell, per_cell, pp.fibre_length);
    tbb::parallel_for(0, H, [&](int y) {
      for (int x = 0; x < W; ++x) fibre[size_t(y) * W + x] = nearest_fibre(cells, x, y);
    });
  }

  const NoiseLattice blotch(seed, kBlotch, pp.grain, pp.grain > 0 ? W : 0, H);
  const NoiseLattice holes(seed, kHole, pp.grain, pp.grain > 0 ? W : 0, H);
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      // Eq. 4.1, rand() half papel by papel, half in blotches `grain` across.
      float r = white(seed, kAbsorbency, x, y);
      if (pp.grain > 0) r = 0.05f * r + 0.95f * blotch.at(x, y);
      const float on_fibre = lines ? fibre[size_t(y) * W + x].strength : 0.0f;
      const float a = std::clamp(
          pp.absorbency_base + pp.absorbency_var * r + pp.fibre_absorbency * on_fibre, 0.0f, 1.0f);
      const size_t i = p.index(x, y);
      p.absorbency[i] = a;
      // Holes vary with the fibres' spacing, over a few papels rather than papel by papel.
      const float h = pp.grain > 0 ? holes.at(x, y) : white(seed, kHole, x, y);
      p.hole[i] = pp.hole_base + pp.hole_var * h;
    }
  });

  // The angle of each neighbour direction (y down), worked out once rather than per papel.
  float direction_angle[8];
  for (int k = 0; k < 8; ++k)
    direction_angle[k] = std::atan2(float(-kNeighbourDy[k]), float(kNeighbourDx[k]));
  const bool wandering = pp.fibres == FibreLayout::Random;
  const NoiseLattice fibre_angle(seed, kFibre, pp.fibre_length, wandering ? W : 0, H);
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const size_t i = p.index(x, y);
      // The texture mask m_k: random fibres have a direction that wanders over fibre_length
      // papels; woven threads run horizontally and vertically, the weft stronger, alternating
      // over and under every weave_period papels.
      float mask[8], mask_sum = 0, absorb[8], absorb_sum = 0;
      float theta = 0;
      if (pp.fibres == FibreLayout::Random) {
        theta = 2 * std::numbers::pi_v<float> * fibre_angle.at(x, y);
        if (lines && fibre[size_t(y) * W + x].strength > 0) theta = fibre[size_t(y) * W + x].angle;
      }
      const bool over = ((int(x / pp.weave_period) + int(y / pp.weave_period)) & 1) != 0;
      for (int k = 0; k < 8; ++k) {
        const int nx = x + kNeighbourDx[k], ny = y + kNeighbourDy[k];
        const bool inside = nx >= 0 && ny >= 0 && nx < W && ny < H;
        float along;
        if (pp.fibres == FibreLayout::Random) {
          const float c = std::cos(direction_angle[k] - theta);
          along = c * c;
        } else {
          const bool horizontal = kNeighbourDy[k] == 0, vertical = kNeighbourDx[k] == 0;
          const float weft = pp.weave_aspect * (over ? 1.3f : 1.0f), warp = over ? 1.0f : 1.3f;
          along = horizontal ? weft : vertical ? warp : 0.15f;
        }
        mask[k] = inside ? (1 - pp.fibre_strength) + pp.fibre_strength * along : 0.0f;
        absorb[k] = inside ? p.absorbency[p.index(nx, ny)] : 0.0f;
        mask_sum += mask[k], absorb_sum += absorb[k];
      }
      for (int k = 0; k < 8; ++k) {
        const float A = absorb_sum > 0 ? absorb[k] / absorb_sum : 0;  // eq. 4.6
        const float m = mask_sum > 0 ? mask[k] / mask_sum : 0;
        p.pull[k][i] = pp.absorbency_weight * A + pp.texture_weight * m;
      }
    }
  });
  return p;
}

}  // namespace tsun
