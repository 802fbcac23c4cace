// A sheet of paper made of papels (thesis 4.1): absorbency, hole diameter and the fibre
// texture's direction weights per papel. Made from the paper's parameters and a seed only, so
// it is the same on every frame, like a real sheet fixed under the camera.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "tsun/core/huge_pages.h"
#include "tsun/paper/paper_params.h"

namespace tsun {

// The eight neighbours, counter-clockwise from east (y is down: north is dy = -1).
constexpr int kNeighbourDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kNeighbourDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};

struct PaperSheet {
  int width = 0, height = 0;
  // Planes on fresh zero pages (ZeroPages): made in parallel, not zeroed by one thread first.
  // Grids with a border of one papel all round (index = kLead + (y + 1) * stride + x + 1), so
  // every papel's eight neighbours can be read without a test; kSlack papels past the end, so
  // a loop working several papels at once may read past the last row's end, and kLead before
  // the start, so one working the border column reads that column's neighbours too (the
  // diffusion's tile at the top left read the papel before the grid: found by ASan).
  static constexpr size_t kSlack = 64;
  static constexpr size_t kLead = 1;
  int stride = 0;
  // What follows from a papel's absorbency alone is worked out where it is read, not kept:
  // water_held() and out_rate() below, and the pulls' sum (the eight added in order of k).
  ZeroPagesVector<float> absorbency;  // eq. 4.1
  ZeroPagesVector<float> hole;        // diameter, in fine particle diameters
  // Per direction k: alpha2 A_k + alpha3 m_k (eqs. 4.6 and the texture mask), zero towards
  // the border. Eight planes.
  std::array<ZeroPagesVector<float>, 8> pull;

  size_t index(int x, int y) const { return kLead + size_t(y + 1) * stride + size_t(x + 1); }
  size_t grid_size() const { return kLead + size_t(stride) * (height + 2) + kSlack; }
  // The stride and grid size make_paper gives a sheet of width x height papels.
  static int stride_for(int width) { return width + 2; }
  static size_t grid_size_for(int width, int height) {
    return kLead + size_t(stride_for(width)) * (height + 2) + kSlack;
  }
};

PaperSheet make_paper(const PaperParams& params, int width, int height, uint64_t seed);

// Eq. 4.1's premise: the water a papel keeps from the ink passing through it grows with its
// fibres, Absorbency(p) ~ N ~ Q. So the fibres hold the most, and as the paper dries they keep
// their ink rather than give it up to the drier paper between them.
// Both take a float or four or eight lanes of them, with the same operations on each.
template <typename F>
F water_held(const PaperParams& p, F absorbency) {
  return p.retention * absorbency;
}
// K(p), eq. 4.2: the share of its free water a papel can pass on in a step, at most all of it.
template <typename F>
F out_rate(const PaperParams& p, F absorbency) {
  const F k = p.flow_base + p.flow_diff * absorbency * absorbency;
  return k < 1.0f ? k : F{} + 1.0f;  // std::min(1, k), lane by lane
}

}  // namespace tsun
