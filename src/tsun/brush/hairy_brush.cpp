#include "tsun/brush/hairy_brush.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tsun/brush/bristles.h"
#include "tsun/brush/cardinal_spline.h"
#include "tsun/core/random.h"

namespace tsun {
namespace {

// Streams of the counter-based generator, so no two uses share a number.
enum RandomStream : uint64_t { kBristleNoise = 1, kGapStart = 2, kGapLength = 3 };

// Smallest bristle footprint: the pixel-scale filter that keeps edges smooth.
constexpr float kMinFootprint = 0.75f;
// Path samples this far apart (pixels of chord) follow the spline to a twentieth of a pixel
// on the curves strokes have; the nearest-sample search below leaves no gaps at any spacing.
constexpr float kPathStep = 3.0f;

float lerp(float a, float b, float t) {
  return a + (b - a) * t;
}

// An approximately normal number (sum of four uniforms), mean 0 and variance 1.
float normal_noise(uint64_t seed, uint64_t id, uint64_t bristle) {
  double sum = 0;
  for (uint64_t k = 0; k < 4; ++k) sum += random_uniform({seed, id, bristle, kBristleNoise, k});
  return float((sum - 2.0) * std::sqrt(3.0));
}

}  // namespace

PreparedStroke HairyBrush::prepare(const Stroke& stroke, int W, int H) const {
  PreparedStroke p;
  p.layer = stroke.layer;
  p.technique = stroke.technique;
  p.brush = stroke.brush;
  if (stroke.points.size() < 2) return p;

  // The centre's path: the Cardinal spline sampled finely, the brush's axes, pressure and ink
  // interpolated linearly between control points (Fig 5.3).
  std::vector<V2f> control;
  for (const StrokePoint& c : stroke.points) control.push_back(c.position);
  const BrushParams& brush = stroke.brush;
  // Bristle footprint radius: from the spacing of the bristle tracks and the water in the
  // brush (wet effect mu): a wet brush's tracks merge into a smooth stroke, a dry one's show.
  std::vector<BristleSite> sites = bristle_sites(brush.base_angle, brush.bristles_per_radius);
  float across_max = 0;
  for (const BristleSite& s : sites) across_max = std::max(across_max, std::abs(s.across));
  std::vector<float> tracks;
  for (const BristleSite& s : sites) tracks.push_back(across_max > 0 ? s.across / across_max : 0);
  std::sort(tracks.begin(), tracks.end());
  float track_gap = 0;
  for (size_t i = 1; i < tracks.size(); ++i)
    track_gap = std::max(track_gap, tracks[i] - tracks[i - 1]);
  if (track_gap <= 0) track_gap = 1;
  const float wet = brush.wetness / 255;
  const float spread = track_gap * (0.35f + 1.3f * wet);

  for (const SplineSample& s : sample_cardinal(control, stroke.tension, kPathStep)) {
    if (!p.position.empty() && (s.position - p.position.back()).length() < 1e-4f) continue;
    size_t i = std::min(size_t(s.segment_position), stroke.points.size() - 2);
    float u = std::clamp(s.segment_position - float(i), 0.0f, 1.0f);
    const StrokePoint &c0 = stroke.points[i], &c1 = stroke.points[i + 1];
    p.arc.push_back(p.position.empty() ? 0
                                       : p.arc.back() + (s.position - p.position.back()).length());
    p.position.push_back(s.position);
    p.a.push_back(std::max(0.0f, lerp(c0.a, c1.a, u)));
    p.b.push_back(std::max(0.0f, lerp(c0.b, c1.b, u)));
    p.pressure.push_back(std::clamp(lerp(c0.pressure, c1.pressure, u), 0.0f, 1.0f));
    p.ink.push_back(std::clamp(lerp(c0.ink, c1.ink, u), 0.0f, 1.0f));
    p.footprint.push_back(std::max(kMinFootprint, spread * p.b.back()));
  }
  if (p.position.size() < 2) {
    // All control points in one place: a dab, drawn as a stroke of no length going right.
    p.position.push_back(p.position[0] + V2f(1e-3f, 0));
    p.arc.push_back(1e-3f);
    for (auto* v : {&p.a, &p.b, &p.pressure, &p.ink, &p.footprint}) v->push_back(v->back());
  }
  p.length = p.arc.back();

  // Bounds: every sample's ellipse and footprint.
  float reach = 0, xmin = 1e30f, ymin = 1e30f, xmax = -1e30f, ymax = -1e30f;
  for (size_t k = 0; k < p.position.size(); ++k) {
    reach = std::max(reach, std::max(p.a[k], p.b[k]) + p.footprint[k]);
    xmin = std::min(xmin, p.position[k].x), xmax = std::max(xmax, p.position[k].x);
    ymin = std::min(ymin, p.position[k].y), ymax = std::max(ymax, p.position[k].y);
  }
  p.bounds = {std::max(0, int(std::floor(xmin - reach - 1))),
              std::max(0, int(std::floor(ymin - reach - 1))),
              std::min(W, int(std::ceil(xmax + reach + 1))),
              std::min(H, int(std::ceil(ymax + reach + 1)))};
  if (p.bounds.empty()) return p;

  // Bristles: the ink each holds (soaking variation across the region, lambda2, and a random
  // offset per bristle for its material, rho, which a wet brush evens out: the horizontal
  // discontinuity of 5.3.2), and where each runs dry.
  const float dryness = brush.dry_out / 255;
  const int max_gap = int(std::floor(brush.max_gap));
  p.dry_steps = int(std::ceil(p.length)) + 2;
  for (size_t i = 0; i < sites.size(); ++i) {
    PreparedStroke::Bristle b;
    b.along = sites[i].along;
    b.across = across_max > 0 ? sites[i].across / across_max : 0;
    // Normalised distance from the tip: the middle for a vertical brush, an edge for a slanted.
    float from_tip = stroke.technique == Technique::Vertical ? std::abs(b.across)
                     : brush.tip == TipSide::Left            ? (1 - b.across) / 2
                                                             : (1 + b.across) / 2;
    float noise = brush.material / 255 * normal_noise(seed_, stroke.id, i) * (1 - 0.5f * wet);
    b.concentration = 1 - brush.soaking * from_tip + noise;
    b.dry_row = -1;
    b.share = 1;
    // Hard hair splays: the bristle's place in the pressure law moves a little (rho).
    b.splay = brush.material / 255 * 0.5f * normal_noise(seed_, stroke.id, i + (1u << 20));
    // Vertical discontinuity (5.3.2): a bristle runs dry for a gap of at most max_gap pixels,
    // counting down as the brush moves, then deposits again for a while. Gaps come more often
    // the drier the brush (delta-d up, mu down) and the less ink the bristle has left.
    if (dryness > 0 && max_gap >= 1) {
      b.dry_row = int(p.dry.size() / p.dry_steps);
      p.dry.resize(p.dry.size() + p.dry_steps, 0);
      uint8_t* row = p.dry.data() + size_t(b.dry_row) * p.dry_steps;
      int gap_left = 0, recover = 0;
      for (int k = 0; k < p.dry_steps; ++k) {
        if (gap_left > 0) {
          row[k] = 1, --gap_left;
          continue;
        }
        if (recover > 0) {
          --recover;
          continue;
        }
        float load = b.concentration * (1 - brush.ink_decreasing * std::min(1.0f, k / p.length));
        float chance = dryness * (1 - wet) * (1 - wet) * (1 - std::clamp(load, 0.0f, 1.0f));
        if (random_uniform({seed_, stroke.id, i, kGapStart, uint64_t(k)}) >= chance) continue;
        int gap = 1 + int(random_uniform({seed_, stroke.id, i, kGapLength, uint64_t(k)}) * max_gap);
        gap = std::min(gap, max_gap);
        row[k] = 1;
        gap_left = gap - 1;
        recover = (gap + 1) / 2;
      }
    }
    p.bristles.push_back(b);
  }
  std::stable_sort(p.bristles.begin(), p.bristles.end(),
                   [](const auto& x, const auto& y) { return x.across < y.across; });
  // Bristles on one track (theta and 180 - theta) share its footprint.
  for (size_t i = 0; i < p.bristles.size();) {
    size_t j = i;
    while (j < p.bristles.size() && p.bristles[j].across - p.bristles[i].across < 1e-4f) ++j;
    for (size_t k = i; k < j; ++k) p.bristles[k].share = 1.0f / float(j - i);
    i = j;
  }
  return p;
}

uint64_t HairyBrush::paint(const PreparedStroke& p, const PixelBox& box, BrushScratch& scratch,
                           Canvas& canvas) const {
  const PixelBox r{std::max(box.x0, p.bounds.x0), std::max(box.y0, p.bounds.y0),
                   std::min(box.x1, p.bounds.x1), std::min(box.y1, p.bounds.y1)};
  if (r.empty() || p.position.size() < 2) return 0;
  const int rw = r.x1 - r.x0, rh = r.y1 - r.y0;
  // Per pixel: squared distance to the nearest point of the path, and that point as segment
  // index + parameter. The nearest point gives the pixel's place in the stroke's own frame,
  // which turns with the tangent (eqs. 5.3, 5.4).
  scratch.distance2.assign(size_t(rw) * rh, INFINITY);
  scratch.segment.resize(size_t(rw) * rh);
  scratch.t.resize(size_t(rw) * rh);
  float* best = scratch.distance2.data();
  const size_t segments = p.position.size() - 1;
  for (size_t k = 0; k < segments; ++k) {
    const V2f p0 = p.position[k], d = p.position[k + 1] - p0;
    const float len2 = d.length2();
    const float reach = std::max({p.a[k], p.b[k], p.a[k + 1], p.b[k + 1]}) +
                        std::max(p.footprint[k], p.footprint[k + 1]) + 1;
    // The first and last segments extend past the ends, for the ellipse's caps.
    const float tmin = k == 0 ? -1e30f : 0, tmax = k + 1 == segments ? 1e30f : 1;
    int x0 = std::max(r.x0, int(std::floor(std::min(p0.x, p0.x + d.x) - reach)));
    int x1 = std::min(r.x1, int(std::ceil(std::max(p0.x, p0.x + d.x) + reach)) + 1);
    int y0 = std::max(r.y0, int(std::floor(std::min(p0.y, p0.y + d.y) - reach)));
    int y1 = std::min(r.y1, int(std::ceil(std::max(p0.y, p0.y + d.y) + reach)) + 1);
    for (int y = y0; y < y1; ++y) {
      float* brow = best + size_t(y - r.y0) * rw - r.x0;
      int32_t* srow = scratch.segment.data() + size_t(y - r.y0) * rw - r.x0;
      float* trow = scratch.t.data() + size_t(y - r.y0) * rw - r.x0;
      const float wy = y + 0.5f - p0.y;
      for (int x = x0; x < x1; ++x) {
        const float wx = x + 0.5f - p0.x;
        const float t = std::clamp((wx * d.x + wy * d.y) / len2, tmin, tmax);
        const float ex = wx - t * d.x, ey = wy - t * d.y;
        const float dist2 = ex * ex + ey * ey;
        if (dist2 < brow[x] && dist2 < reach * reach) {
          brow[x] = dist2, srow[x] = int32_t(k), trow[x] = t;
        }
      }
    }
  }

  const BrushParams& brush = p.brush;
  const bool slanted = p.technique == Technique::Slanted;
  const float wet = brush.wetness / 255;
  uint64_t deposits = 0;
  std::vector<float> across(p.bristles.size());
  for (size_t i = 0; i < p.bristles.size(); ++i) across[i] = p.bristles[i].across;

  for (int y = r.y0; y < r.y1; ++y) {
    const float* brow = best + size_t(y - r.y0) * rw - r.x0;
    const int32_t* srow = scratch.segment.data() + size_t(y - r.y0) * rw - r.x0;
    const float* trow = scratch.t.data() + size_t(y - r.y0) * rw - r.x0;
    for (int x = r.x0; x < r.x1; ++x) {
      if (!std::isfinite(brow[x])) continue;
      const size_t k = size_t(srow[x]);
      const float t = trow[x];
      const V2f p0 = p.position[k], d = p.position[k + 1] - p0;
      const float seg_len = p.arc[k + 1] - p.arc[k];
      const V2f e = V2f(x + 0.5f, y + 0.5f) - (p0 + d * t);
      // Signed distance across the motion, positive to the left (y is down on paper).
      const V2f left = V2f(d.y, -d.x) / seg_len;
      const float v = (e.x * left.x + e.y * left.y) >= 0 ? e.length() : -e.length();
      const float s = p.arc[k] + t * seg_len;
      const float tc = std::clamp(t, 0.0f, 1.0f);
      const float A = lerp(p.a[k], p.a[k + 1], tc), B = lerp(p.b[k], p.b[k + 1], tc);
      const float rb = lerp(p.footprint[k], p.footprint[k + 1], tc);
      const float ink = lerp(p.ink[k], p.ink[k + 1], tc);
      float pressure;
      if (slanted) {
        pressure = slanted_pressure(brush, s / p.length);
      } else {
        pressure = lerp(p.pressure[k], p.pressure[k + 1], tc);
      }
      if (pressure <= 0 || ink <= 0) continue;
      // Bristle tracks sit inside the ellipse so the painted edge (half the footprint) is at B.
      const float Be = std::max(0.0f, B - rb / 2);
      const float coverage = std::min(1.0f, 2 * B / rb);
      // Only bristles whose track passes within a footprint of this pixel can touch it.
      size_t i0 = 0, i1 = across.size();
      if (Be > 1e-6f) {
        i0 = std::lower_bound(across.begin(), across.end(), (v - rb) / Be) - across.begin();
        i1 = std::upper_bound(across.begin(), across.end(), (v + rb) / Be) - across.begin();
      }
      // Every bristle passing over the pixel covers part of it by its footprint (bristles on
      // one track share theirs); those touching the paper with ink lay their pressure weight
      // times their load there. Overlapping footprints are averaged, so a wet brush's dense
      // tracks merge, and a bristle in a dry-out gap leaves its share of the pixel bare.
      float cover = 0, ink_sum = 0, water_sum = 0;
      for (size_t i = i0; i < i1; ++i) {
        const PreparedStroke::Bristle& b = p.bristles[i];
        const float lateral = b.across * Be;
        const float off = std::abs(lateral - v);
        if (off >= rb) continue;
        // The centre was at sigma when this bristle passed over the pixel.
        const float sigma = s - A * b.along;
        if (sigma < 0 || sigma > p.length) continue;
        const float footprint = (1 - off / rb) * b.share;
        cover += footprint;
        // In a dry-out gap, with its ends softened over a pixel.
        float wet_here = 1;
        if (b.dry_row >= 0) {
          const uint8_t* dry = p.dry.data() + size_t(b.dry_row) * p.dry_steps;
          const int k = std::min(int(sigma), p.dry_steps - 2);
          const float t = std::min(sigma - float(k), 1.0f);
          wet_here = 1 - (dry[k] + (dry[k + 1] - dry[k]) * t);
          if (wet_here <= 0) continue;
        }
        // Eq. 5.6, f = the bristle's distance from the tip over the farthest edge's (2B for a
        // slanted brush, whose tip is on one edge; B for an upright one, tip in the middle; hard
        // hair splays: rho moves it a little). Bristles touch where f < P; one at the contact edge
        // lifts over a footprint's width instead of at once, so the edge does not step from track
        // to track.
        const float reach = slanted ? 2 * B : B;
        const float f = (slanted ? (brush.tip == TipSide::Left ? B - lateral : B + lateral)
                                 : std::abs(lateral)) /
                            reach +
                        b.splay;
        const float contact = std::clamp((pressure - f) * reach / rb + 0.5f, 0.0f, 1.0f);
        if (contact <= 0) continue;
        const float weight = f < pressure ? pressure_weight(std::max(f, 0.0f), pressure) : pressure;
        // Ink decreasing (lambda1) along the stroke.
        const float load = std::clamp(
            b.concentration * (1 - brush.ink_decreasing * (sigma / p.length)), 0.0f, 1.0f);
        ink_sum += footprint * wet_here * contact * weight * load;
        water_sum += footprint * wet_here * contact * weight;
        ++deposits;
      }
      if (ink_sum <= 0 && water_sum <= 0) continue;
      const float norm = coverage / std::max(1.0f, cover);
      canvas.deposit(p.layer, x, y, ink * ink_sum * norm, wet * water_sum * norm);
    }
  }
  return deposits;
}

BrushStats paint_strokes(const std::vector<Stroke>& strokes, uint64_t seed, Canvas& canvas) {
  const int W = canvas.width(), H = canvas.height();
  std::vector<size_t> order(strokes.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return strokes[a].layer != strokes[b].layer ? strokes[a].layer < strokes[b].layer
                                                : strokes[a].id < strokes[b].id;
  });
  const HairyBrush brush(seed);
  std::vector<PreparedStroke> prepared(strokes.size());
  tbb::parallel_for(size_t(0), order.size(),
                    [&](size_t i) { prepared[i] = brush.prepare(strokes[order[i]], W, H); });

  // Tiles of the canvas, each with the strokes that touch it, in paint order.
  constexpr int kTile = 64;
  const int tx = (W + kTile - 1) / kTile, ty = (H + kTile - 1) / kTile;
  std::vector<std::vector<uint32_t>> tiles(size_t(tx) * ty);
  for (size_t i = 0; i < prepared.size(); ++i) {
    const PixelBox& b = prepared[i].bounds;
    if (b.empty()) continue;
    for (int y = b.y0 / kTile; y <= (b.y1 - 1) / kTile; ++y)
      for (int x = b.x0 / kTile; x <= (b.x1 - 1) / kTile; ++x)
        tiles[size_t(y) * tx + x].push_back(uint32_t(i));
  }
  std::vector<uint64_t> deposits(tiles.size(), 0);
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t t) {
    const int x0 = int(t % tx) * kTile, y0 = int(t / tx) * kTile;
    const PixelBox box{x0, y0, std::min(W, x0 + kTile), std::min(H, y0 + kTile)};
    BrushScratch scratch;
    for (uint32_t i : tiles[t]) deposits[t] += brush.paint(prepared[i], box, scratch, canvas);
  });
  BrushStats stats;
  stats.strokes = strokes.size();
  for (uint64_t d : deposits) stats.bristle_deposits += d;
  return stats;
}

}  // namespace tsun
