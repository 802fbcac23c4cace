#include "tsun/brush/bristle_sums.h"

#include "tsun/core/lanes.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tsun {
namespace {
constexpr float kDryScale = 1.0f / 255;  // a dry-out row's 255: fully dry
}  // namespace

void BristleArrays::resize(size_t n) {
  count = n;
  const size_t padded = n + kLanes;
  for (auto* v : {&across, &along, &share, &tip_offset, &tip_across, &concentration, &ink_use})
    v->assign(padded, 0.0f);
  dry_offset.assign(padded, 0);
}

BristleSums sum_bristles_reference(const BristleArrays& b, size_t i0, size_t i1,
                                   const PixelBrush& px) {
  BristleSums sum;
  // Dry-out rows are read at the pixel's own place along the path, interpolated between pixels.
  const float at = std::clamp(px.s, 0.0f, float(px.dry_last));
  const int j = int(at);
  const float frac = at - float(j);
  for (size_t i = i0; i < i1; ++i) {
    const float footprint =
        std::max(0.0f, 1 - std::abs(b.across[i] * px.track_scale - px.v) * px.inv_footprint) *
        b.share[i];
    // The centre was at sigma when this bristle passed over the pixel.
    const float sigma = px.s - px.short_axis * b.along[i];
    const float passes = ((sigma >= 0) & (sigma <= px.length)) ? footprint : 0.0f;
    // In a dry-out gap (the row's 0-255: how dry).
    const uint8_t* row = px.dry + b.dry_offset[i] + j;
    const float wet = 1 - (row[0] + float(row[1] - row[0]) * frac) * kDryScale;
    // Eq. 5.6: bristles touch where f < P; one at the contact edge lifts over a footprint's
    // width instead of at once. Past the edge a bristle keeps the edge's weight, P.
    const float f = b.tip_offset[i] + px.tip_scale * b.tip_across[i];
    const float contact = std::clamp((px.pressure - f) * px.edge + 0.5f, 0.0f, 1.0f);
    const float weight =
        f < px.pressure ? 1 + std::max(f, 0.0f) * (1 - px.inv_pressure) : px.pressure;
    const float load = std::clamp(b.concentration[i] - b.ink_use[i] * sigma, 0.0f, 1.0f);
    const float laid = passes * wet * contact * weight;
    sum.cover += passes;
    sum.ink += laid * load;
    sum.water += laid;
  }
  return sum;
}

namespace {
using lanes::clamp01;
using lanes::f4;
using lanes::i4;
using lanes::select;
using lanes::vabs;
using lanes::vmax;
using lanes::vmin;

f4 load(const std::vector<float>& v, size_t i) {
  return lanes::load(v.data() + i);
}
}  // namespace

BristleSums sum_bristles(const BristleArrays& b, size_t i0, size_t i1, const PixelBrush& px) {
  const f4 zero{}, one = zero + 1.0f;
  const float at = std::clamp(px.s, 0.0f, float(px.dry_last));
  const int j = int(at);
  const float frac = at - float(j);
  f4 cover = zero, ink = zero, water = zero;
  for (size_t i = i0; i < i1; i += BristleArrays::kLanes) {
    const i4 lane = i4{0, 1, 2, 3} + int32_t(i);
    const f4 footprint =
        vmax(zero, one - vabs(load(b.across, i) * px.track_scale - px.v) * px.inv_footprint) *
        load(b.share, i);
    const f4 sigma = px.s - px.short_axis * load(b.along, i);
    const f4 passes =
        select((sigma >= 0) & (sigma <= px.length) & (lane < int32_t(i1)), footprint, zero);
    f4 d0, d1;
    for (size_t l = 0; l < BristleArrays::kLanes; ++l) {
      const uint8_t* row = px.dry + b.dry_offset[i + l] + j;
      d0[l] = row[0], d1[l] = row[1];
    }
    const f4 wet = one - (d0 + (d1 - d0) * frac) * kDryScale;
    const f4 f = load(b.tip_offset, i) + px.tip_scale * load(b.tip_across, i);
    const f4 contact = clamp01((px.pressure - f) * px.edge + 0.5f);
    const f4 weight =
        select(f < px.pressure, one + vmax(f, zero) * (1 - px.inv_pressure), zero + px.pressure);
    const f4 ink_load = clamp01(load(b.concentration, i) - load(b.ink_use, i) * sigma);
    const f4 laid = passes * wet * contact * weight;
    cover += passes;
    ink += laid * ink_load;
    water += laid;
  }
  // Lanes summed in a fixed order: the same result on every run and thread.
  return {(cover[0] + cover[1]) + (cover[2] + cover[3]), (ink[0] + ink[1]) + (ink[2] + ink[3]),
          (water[0] + water[1]) + (water[2] + water[3])};
}

}  // namespace tsun
