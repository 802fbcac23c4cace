#include "tsun/brush/hairy_brush.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "tsun/brush/bristle_sums.h"
#include "tsun/brush/bristles.h"
#include "tsun/brush/cardinal_spline.h"
#include "tsun/core/lanes.h"
#include "tsun/core/random.h"

namespace tsun {
namespace {

// Streams of the counter-based generator, so no two uses share a number.
enum RandomStream : uint64_t { kBristleNoise = 1, kDryNoise = 2, kDryDetail = 3 };

// How quickly the flying white's threshold rises at full dryness (delta-d 255, mu 0): the
// threshold is sqrt(delta-d (1 - mu)^2) times this, times (1 - the load left), times along.
constexpr float kDryGain = 5.0f;
// A bristle's gap fades in as its noise falls this far below the threshold: its ends are soft,
// and where the noise only just dips under, the track pales instead of breaking.
constexpr float kDryEdge = 0.08f;
// Smallest bristle footprint, in pixels at 1080 lines (the brush's model); and, in the canvas's
// own pixels, the filter that keeps edges smooth (a footprint is never narrower than this there).
constexpr float kMinFootprint = 0.75f;
// Path samples this far apart (pixels of chord) follow the spline to a twentieth of a pixel
// on the curves strokes have; the nearest-sample search below leaves no gaps at any spacing.
constexpr float kPathStep = 5.0f;

TSUN_INLINE float lerp(float a, float b, float t) {
  return a + (b - a) * t;
}

// The width the bristles paint across a stroke, in footprints: the integral of the pixels'
// cover, min(1, the footprints over the pixel), for the tracks at `tracks` (-1 to 1) times
// `beta`, the tracks' half-width over the footprint. The painter averages overlapping
// footprints, so tracks closer together than a footprint paint its whole width. Exact: the
// footprints' sum is piecewise linear between its knots.
float painted_footprints(const std::vector<float>& tracks, float beta) {
  std::vector<std::pair<float, float>> knots;  // (u, change of slope)
  for (float t : tracks) {
    const float c = t * beta;
    knots.push_back({c - 1, 1}), knots.push_back({c, -2}), knots.push_back({c + 1, 1});
  }
  std::sort(knots.begin(), knots.end());
  double width = 0, cover = 0, slope = 0;
  for (size_t i = 0; i + 1 < knots.size(); ++i) {
    slope += knots[i].second;
    const double du = knots[i + 1].first - knots[i].first, next = cover + slope * du;
    if (cover >= 1 && next >= 1) {
      width += du;
    } else if (cover <= 1 && next <= 1) {
      width += 0.5 * (cover + next) * du;
    } else {  // crosses 1: the part under it as a trapezoid, the rest whole
      const double at = (1 - cover) / (next - cover) * du;
      width += cover < 1 ? 0.5 * (cover + 1) * at + (du - at) : at + 0.5 * (1 + next) * (du - at);
    }
    cover = next;
  }
  return float(width);
}

// The largest distance of a bristle across the brush: the bristles' places are given over it.
float across_extent(const std::vector<BristleSite>& sites) {
  float across_max = 0;
  for (const BristleSite& s : sites) across_max = std::max(across_max, std::abs(s.across));
  return across_max;
}

// Each bristle's place across the brush (-1 to 1), sorted: bristles on one track share one.
std::vector<float> bristle_tracks(const std::vector<BristleSite>& sites) {
  const float across_max = across_extent(sites);
  std::vector<float> tracks;
  for (const BristleSite& s : sites) tracks.push_back(across_max > 0 ? s.across / across_max : 0);
  std::sort(tracks.begin(), tracks.end());
  return tracks;
}

// What a brush's bristle layout is known by: the painted-width tables are kept per layout.
std::pair<float, int> brush_layout(const BrushParams& brush) {
  return {brush.base_angle, brush.bristles_per_radius};
}

// painted_footprints at beta from 0 to kBetaTable, a sixteenth apart (past it, it grows as
// 2 beta: a stroke that wide is covered all across), for a brush's tracks.
constexpr float kBetaStep = 1.0f / 16, kBetaTable = 16;
std::vector<float> footprint_table(const BrushParams& brush) {
  std::vector<float> unique;
  for (float t : bristle_tracks(bristle_sites(brush.base_angle, brush.bristles_per_radius)))
    if (unique.empty() || t - unique.back() >= 1e-4f) unique.push_back(t);
  std::vector<float> table;
  for (int i = 0; float(i) * kBetaStep <= kBetaTable; ++i)
    table.push_back(painted_footprints(unique, float(i) * kBetaStep));
  return table;
}
float footprints_from_table(const std::vector<float>& table, float beta) {
  const float at = beta / kBetaStep;
  const size_t cell = size_t(at);
  if (cell + 1 >= table.size()) return table.back() + 2 * (beta - kBetaTable);
  return lerp(table[cell], table[cell + 1], at - float(cell));
}

// An approximately normal number (sum of four uniforms), mean 0 and variance 1.
float normal_noise(uint64_t seed, uint64_t id, uint64_t bristle) {
  // Four 16-bit uniforms from one 64-bit draw.
  const uint64_t bits = random_bits({seed, id, bristle, kBristleNoise});
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += double((bits >> (16 * k)) & 0xffff) / 65536.0;
  return float((sum - 2.0) * std::sqrt(3.0));
}

// A bristle while a stroke is being prepared (PreparedStroke keeps them as arrays).
struct Bristle {
  float along, across, concentration, tip_offset, tip_across;
  int dry_row;  // row of `dry`; row 0 (never dry) for a bristle without gaps
};

// The flying white's noise, in [0, 1]: smooth value noise over the brush's width (a bristle's
// `across`, -1 to 1) and the stroke's own length parameter `along`, read along one bristle
// track. Two octaves: tufts of hair a few tracks wide whose dry streaks run `cell` of along,
// and single tracks with streaks half as long, half as strong. A streak of the first is
// widest in its middle and narrows to one track at its ends, like the white of a dry brush
// dragged across paper. Its value is a pure function of (seed, stroke id, across, along): the
// same wherever the stroke is clipped.
class TrackNoise {
 public:
  // The stroke's two lattices, keyed once per stroke.
  struct Keys {
    Keys(uint64_t seed, uint64_t id)
        : coarse(random_bits({seed, id, kDryNoise})), fine(random_bits({seed, id, kDryDetail})) {}
    uint64_t coarse, fine;
  };

  TrackNoise(const Keys& keys, float across, float cell)
      : coarse_(keys.coarse, across / kTuft, 1 / cell),
        fine_(keys.fine, across / kTrack, 2.0f / cell) {}

  // Moves to the lattice cells of `along` (each octave keeps its last cell, as a track's row
  // asks for along values in order), and returns the range of along [begin, end) they cover
  // and the least value the noise takes there (each octave blends its cell's corners
  // convexly).
  struct Span {
    float begin, end, least;
  };
  Span span(float along) {
    move(coarse_, along), move(fine_, along);
    return {std::max(float(coarse_.cell) * coarse_.width, float(fine_.cell) * fine_.width),
            std::min(float(coarse_.cell + 1) * coarse_.width, float(fine_.cell + 1) * fine_.width),
            (std::min(coarse_.v0, coarse_.v1) + kDetail * std::min(fine_.v0, fine_.v1)) /
                (1 + kDetail)};
  }

  // The noise at an along in the cells span() moved to.
  float operator()(float along) const {
    return (octave(coarse_, along) + kDetail * octave(fine_, along)) / (1 + kDetail);
  }

 private:
  static constexpr float kTuft = 0.15f, kTrack = 0.05f;  // lattice across, share of the half-width
  static constexpr float kDetail = 0.5f;
  struct Octave {
    Octave(uint64_t key, float x, float frequency) : frequency(frequency), width(1 / frequency) {
      const float floor_x = std::floor(x), f = x - floor_x;
      across = f * f * (3 - 2 * f);
      // The lattice rows at or below the track and above it, each a splitmix64 stream along.
      const uint64_t row = uint64_t(int64_t(floor_x));
      low = mix64(key ^ mix64(row)), high = mix64(key ^ mix64(row + 1));
    }
    uint64_t low, high;
    float across;     // smoothstep weight of the row above
    float frequency;  // lattice cells per unit of along
    float width;      // 1 / frequency
    int64_t cell = INT64_MIN;
    float v0 = 0, v1 = 0;  // the two rows blended, at cells `cell` and `cell` + 1
  };
  static float value(const Octave& o, int64_t cell) {
    auto at = [&](uint64_t row) {
      const uint64_t bits = mix64(row + uint64_t(cell) * 0x9e3779b97f4a7c15ull);
      return float(bits >> 40) * (1.0f / 16777216.0f);  // 24 bits: exact in a float
    };
    const float low = at(o.low);
    return low + (at(o.high) - low) * o.across;
  }
  static void move(Octave& o, float along) {
    const int64_t cell = int64_t(std::floor(along * o.frequency));
    if (cell == o.cell) return;
    o.v0 = cell == o.cell + 1 ? o.v1 : value(o, cell);
    o.v1 = value(o, cell + 1);
    o.cell = cell;
  }
  static float octave(const Octave& o, float along) {
    const float f = std::clamp(along * o.frequency - float(o.cell), 0.0f, 1.0f);
    return o.v0 + (o.v1 - o.v0) * (f * f * (3 - 2 * f));
  }
  Octave coarse_, fine_;
};

}  // namespace

void HairyBrush::ready_footprints(const std::vector<Stroke>& strokes) {
  if (scale_ >= 1) return;  // the canvas's footprint is the model's: no table is read
  for (const Stroke& s : strokes) {
    const std::pair<float, int> key = brush_layout(s.brush);
    if (!footprint_tables_.count(key)) footprint_tables_.emplace(key, footprint_table(s.brush));
  }
}

PreparedStroke HairyBrush::prepare(const Stroke& stroke, int W, int H) const {
  PreparedStroke p;
  p.layer = stroke.layer;
  p.start = stroke.start;
  p.at_once = stroke.at_once;
  p.canvas_width = W;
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
  const float across_max = across_extent(sites);
  const std::vector<float> tracks = bristle_tracks(sites);
  float track_gap = 0;
  for (size_t i = 1; i < tracks.size(); ++i)
    track_gap = std::max(track_gap, tracks[i] - tracks[i - 1]);
  if (track_gap <= 0) track_gap = 1;
  const float wet = brush.wetness / 255;
  const float spread = track_gap * (0.35f + 1.3f * wet);
  // The stroke's own length parameter: given at every control point, or (any negative or not a
  // number) the arc length over the path's length, filled in once the path is known.
  const bool along_given =
      std::all_of(stroke.points.begin(), stroke.points.end(),
                  [](const StrokePoint& c) { return std::isfinite(c.along) && c.along >= 0; });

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
    p.along.push_back(along_given ? lerp(c0.along, c1.along, u) : 0.0f);
    // The model's footprint (at 1080 lines, in this canvas's pixels) places the tracks and
    // shapes the contact; the canvas's pixels may need a wider one to sample it.
    p.model_footprint.push_back(std::max(kMinFootprint * scale_, spread * p.b.back()));
    p.footprint.push_back(std::max(kMinFootprint, p.model_footprint.back()));
  }
  if (p.position.size() < 2) {
    // All control points in one place: a dab, drawn as a stroke of no length going right.
    p.position.push_back(p.position[0] + V2f(1e-3f, 0));
    p.arc.push_back(1e-3f);
    for (auto* v : {&p.a, &p.b, &p.pressure, &p.ink, &p.along, &p.footprint, &p.model_footprint})
      v->push_back(v->back());
  }
  p.length = p.arc.back();
  // Where the canvas's footprint is wider than the model's, each sample lays the model's
  // painted width over the wider one's of its pixels' cover, so a small canvas lays the ink a
  // large one does.
  const std::vector<float>* table = nullptr;
  std::vector<float> own_table;  // for a brush ready_footprints() was not given
  for (size_t k = 0; k < p.b.size(); ++k) {
    const float B = p.b[k], rm = p.model_footprint[k], rb = p.footprint[k];
    float share = 1;
    if (rb != rm) {
      if (!table) {
        auto it = footprint_tables_.find(brush_layout(brush));
        if (it != footprint_tables_.end()) {
          table = &it->second;
        } else {
          own_table = footprint_table(brush);
          table = &own_table;
        }
      }
      const float Be = std::max(0.0f, B - rm / 2);
      const float painted = rb * footprints_from_table(*table, Be / rb);
      if (painted > 0)
        share *= std::min(1.0f, rm * footprints_from_table(*table, Be / rm) / painted);
    }
    p.coverage.push_back(share);
  }
  if (!along_given)
    for (size_t k = 0; k < p.arc.size(); ++k) p.along[k] = p.arc[k] / p.length;
  // A slanted stroke's pressure is a function of its length (eqs. 5.7, 5.8).
  if (stroke.technique == Technique::Slanted)
    for (size_t k = 0; k < p.arc.size(); ++k)
      p.pressure[k] = slanted_pressure(brush, p.arc[k] / p.length);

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
  std::vector<Bristle> bristles;
  for (size_t i = 0; i < sites.size(); ++i) {
    Bristle b;
    b.along = sites[i].along;
    b.across = across_max > 0 ? sites[i].across / across_max : 0;
    // Normalised distance from the tip: the middle for a vertical brush, an edge for a slanted.
    float from_tip = stroke.technique == Technique::Vertical ? std::abs(b.across)
                     : brush.tip == TipSide::Left            ? (1 - b.across) / 2
                                                             : (1 + b.across) / 2;
    float noise = brush.material / 255 * normal_noise(seed_, stroke.id, i) * (1 - 0.5f * wet);
    b.concentration = 1 - brush.soaking * from_tip + noise;
    b.dry_row = 0;
    // Hard hair splays: the bristle's place in the pressure law moves a little (rho).
    const float splay =
        brush.material / 255 * 0.5f * normal_noise(seed_, stroke.id, i + (1u << 20));
    // f, the distance from the tip over the farthest edge's: |across| Be / B upright (tip in
    // the middle), 0.5 -+ across Be / 2B slanted (tip on the left or right edge).
    const bool upright = stroke.technique == Technique::Vertical;
    b.tip_offset = (upright ? 0.0f : 0.5f) + splay;
    b.tip_across =
        upright ? std::abs(b.across) : (brush.tip == TipSide::Left ? -b.across : b.across);
    bristles.push_back(b);
  }
  std::stable_sort(bristles.begin(), bristles.end(),
                   [](const Bristle& x, const Bristle& y) { return x.across < y.across; });

  // Ink decreasing (lambda1) by the stroke's own length parameter: a bristle holds
  // concentration (1 - lambda1 along) there, so a stretch of a stroke carries the ink the whole
  // stroke had at that place. `along` runs nearly evenly with the arc, so the load is kept as
  // a start and a slope per pixel of path, as the painter reads it.
  const float along0 = p.along.front(), along1 = p.along.back();
  const float lambda1 = brush.ink_decreasing;

  // Vertical discontinuity (5.3.2), flying white: a track of bristles runs dry where the noise
  // along it (TrackNoise) falls below a threshold that rises as its ink runs low (1 - load), as
  // it dries on its way (along: none where the brush first touches) and with the brush's
  // dryness, delta-d (1 - mu)^2: dry streaks along the tracks, growing towards the stroke's
  // end, at the same place of the stroke however it is clipped. A track's row holds its state
  // at each pixel of path, read by the painter at the pixel's own place (the arc length of its
  // nearest point of the path): every bristle of the track leaves the same gap there.
  const float dryness = brush.dry_out / 255;
  const float gain = kDryGain * std::sqrt(dryness) * (1 - wet);
  p.dry_steps = int(std::ceil(p.length)) + 2;
  p.dry.assign(size_t(p.dry_steps), 0);  // row 0: for the bristles that never run dry
  if (gain > 0) {
    // along at each pixel of path (the arc at row index j is j; past the end, by the last
    // segment's slope).
    const size_t last = p.arc.size() - 1;
    const size_t steps = size_t(p.dry_steps);
    std::vector<float> along_at(steps);
    for (size_t j = 0, k = 0; j < steps; ++j) {
      const float s = float(j);
      while (k + 1 < last && p.arc[k + 1] < s) ++k;
      const float span = p.arc[k + 1] - p.arc[k];
      along_at[j] = lerp(p.along[k], p.along[k + 1], span > 0 ? (s - p.arc[k]) / span : 0);
    }
    const float along_max = *std::max_element(along_at.begin(), along_at.end());
    std::vector<uint8_t> row(steps);
    const TrackNoise::Keys keys(seed_, stroke.id);
    for (size_t i = 0; i < bristles.size();) {
      // One row per track: its bristles' mean load.
      size_t end = i;
      float concentration = 0;
      while (end < bristles.size() && bristles[end].across - bristles[i].across < 1e-4f)
        concentration += bristles[end++].concentration;
      concentration /= float(end - i);
      const size_t first = i;
      i = end;
      auto threshold = [&](float along) {
        const float load = std::clamp(concentration * (1 - lambda1 * along), 0.0f, 1.0f);
        return std::min(1.0f, gain * (1 - load) * std::max(along, 0.0f));
      };
      // With a concentration >= 0 the threshold grows with along.
      const bool monotonic = concentration >= 0;
      if (monotonic && threshold(along_max) <= 0) continue;  // never dry
      TrackNoise noise(keys, bristles[first].across, brush.gap_length);
      std::fill(row.begin(), row.end(), uint8_t(0));
      uint8_t dries = 0;
      // Run by run of pixels whose along stays in one cell of each octave. Where the noise
      // cannot fall below the threshold over the cells the row stays 0 without working the
      // noise out: most of a loaded brush's path.
      for (size_t step = 0; step < steps;) {
        const TrackNoise::Span span = noise.span(along_at[step]);
        size_t run_end = step + 1;
        while (run_end < steps && along_at[run_end] >= span.begin && along_at[run_end] < span.end)
          ++run_end;
        if (!monotonic || span.least < threshold(span.end))
          for (size_t k = step; k < run_end; ++k) {
            const float depth = (threshold(along_at[k]) - noise(along_at[k])) * (1 / kDryEdge);
            row[k] = uint8_t(255 * std::clamp(depth, 0.0f, 1.0f) + 0.5f);
            dries |= row[k];
          }
        step = run_end;
      }
      if (!dries) continue;  // row 0 serves
      const int dry_row = int(p.dry.size() / steps);
      p.dry.insert(p.dry.end(), row.begin(), row.end());
      for (size_t k = first; k < end; ++k) bristles[k].dry_row = dry_row;
    }
  }

  BristleArrays& out = p.bristles;
  out.resize(bristles.size());
  for (size_t i = 0; i < bristles.size();) {
    // Bristles on one track (theta and 180 - theta) share its footprint.
    size_t j = i;
    while (j < bristles.size() && bristles[j].across - bristles[i].across < 1e-4f) ++j;
    for (size_t k = i; k < j; ++k) {
      const Bristle& b = bristles[k];
      out.across[k] = b.across, out.along[k] = b.along, out.share[k] = 1.0f / float(j - i);
      out.tip_offset[k] = b.tip_offset, out.tip_across[k] = b.tip_across;
      out.concentration[k] = b.concentration * (1 - lambda1 * along0);
      out.ink_use[k] = b.concentration * lambda1 * (along1 - along0) / p.length;
      out.dry_offset[k] = b.dry_row * p.dry_steps;
    }
    i = j;
  }
  return p;
}

namespace {

// The x range [x0, x1) of row y whose pixel centres lie in the rectangle around a segment:
// within `half_width` of its line, from `before` behind its start to `after` past its end.
TSUN_INLINE void row_span(V2f p0, V2f dir, float length, float half_width, float before,
                          float after, int y, int& x0, int& x1) {
  float lo = -1e30f, hi = 1e30f;
  const float wy = y + 0.5f - p0.y;
  // Each side of the rectangle: lo_k <= n.x * (x + 0.5 - p0.x) + n.y * wy <= hi_k.
  auto clip = [&](float nx, float ny, float a, float b) {
    const float c = ny * wy;
    if (std::abs(nx) < 1e-9f) {
      if (c < a || c > b) lo = 1, hi = 0;
      return;
    }
    const float inv = 1 / nx;
    float u = (a - c) * inv, v = (b - c) * inv;
    if (u > v) std::swap(u, v);
    lo = std::max(lo, u), hi = std::min(hi, v);
  };
  clip(-dir.y, dir.x, -half_width, half_width);
  clip(dir.x, dir.y, -before, length + after);
  x0 = std::max(x0, int(std::ceil(lo + p0.x - 0.5f)));
  x1 = std::min(x1, int(std::floor(hi + p0.x - 0.5f)) + 1);
}

}  // namespace

// Built for AVX2 too (lanes.h): each row's span ends in a ceil and a floor, which the baseline
// x86-64 has no instruction for (four-style 1080p brush 0.47 s to 0.40 s).
TSUN_AVX2_CLONES uint64_t HairyBrush::paint(const PreparedStroke& p, const PixelBox& box,
                                            BrushScratch& scratch, PaintTarget& target) const {
  const PixelBox r{std::max(box.x0, p.bounds.x0), std::max(box.y0, p.bounds.y0),
                   std::min(box.x1, p.bounds.x1), std::min(box.y1, p.bounds.y1)};
  if (r.empty() || p.position.size() < 2) return 0;
  // Per pixel of the box: squared distance to the nearest point of the path, and that point
  // as segment index + parameter. The nearest point gives the pixel's place in the stroke's
  // own frame, which turns with the tangent (eqs. 5.3, 5.4). The arrays stay at infinity
  // between strokes; only the pixels a stroke touched are visited and reset.
  const int bw = box.x1 - box.x0;
  const size_t area = size_t(bw) * (box.y1 - box.y0);
  if (scratch.distance2.size() != area) {
    scratch.distance2.assign(area, INFINITY);
    scratch.segment.resize(area);
    scratch.t.resize(area);
  }
  scratch.touched.clear();
  float* best = scratch.distance2.data();
  const size_t segments = p.position.size() - 1;
  for (size_t k = 0; k < segments; ++k) {
    const V2f p0 = p.position[k], d = p.position[k + 1] - p0;
    const float len2 = d.length2(), len = std::sqrt(len2), inv_len2 = 1 / len2;
    const V2f dir = d / len;
    const float rb = std::max(p.footprint[k], p.footprint[k + 1]);
    // The canvas's footprint past the model's (0 but on a canvas under 1080 lines).
    const float wider = std::max(p.footprint[k] - p.model_footprint[k],
                                 p.footprint[k + 1] - p.model_footprint[k + 1]);
    // Across: the widest bristle track plus its footprint. Along: past each joint by as much
    // as the outside of the turn there needs; the end segments reach the ellipse's caps.
    const float half_width = std::max(p.b[k], p.b[k + 1]) + rb / 2 + wider / 2 + 0.5f;
    const float cap = std::max(p.a[k], p.a[k + 1]) + rb + 0.5f;
    auto turn = [&](size_t joint) {  // how far the outer wedge of a joint reaches along
      const V2f u = p.position[joint] - p.position[joint - 1];
      const V2f w = p.position[joint + 1] - p.position[joint];
      const float cross = std::abs(u.x * w.y - u.y * w.x), dot = u.x * w.x + u.y * w.y;
      if (dot <= 0) return half_width;
      return std::min(half_width, half_width * cross / (u.length() * w.length()) + 0.5f);
    };
    const float before = k == 0 ? std::max(cap, half_width) : turn(k);
    const float after = k + 1 == segments ? std::max(cap, half_width) : turn(k + 1);
    const float tmin = k == 0 ? -1e30f : 0, tmax = k + 1 == segments ? 1e30f : 1;
    const float reach = std::max(before, after) + half_width;
    const int y0 = std::max(r.y0, int(std::floor(std::min(p0.y, p0.y + d.y) - reach)));
    const int y1 = std::min(r.y1, int(std::ceil(std::max(p0.y, p0.y + d.y) + reach)) + 1);
    for (int y = y0; y < y1; ++y) {
      int x0 = r.x0, x1 = r.x1;
      row_span(p0, dir, len, half_width, before, after, y, x0, x1);
      const int row = (y - box.y0) * bw - box.x0;
      const float wy = y + 0.5f - p0.y;
      for (int x = x0; x < x1; ++x) {
        const float wx = x + 0.5f - p0.x;
        const float t = std::clamp((wx * d.x + wy * d.y) * inv_len2, tmin, tmax);
        const float ex = wx - t * d.x, ey = wy - t * d.y;
        const float dist2 = ex * ex + ey * ey;
        const int at = row + x;
        if (dist2 < best[at]) {
          if (best[at] == INFINITY) scratch.touched.push_back(((y - box.y0) << 16) | (x - box.x0));
          best[at] = dist2, scratch.segment[at] = int32_t(k), scratch.t[at] = t;
        }
      }
    }
  }

  const BrushParams& brush = p.brush;
  const bool slanted = p.technique == Technique::Slanted;
  const float wet = brush.wetness / 255;
  uint64_t deposits = 0;
  // The bristles as arrays, and a table from lateral place to the first bristle at or past it.
  const size_t n = p.bristles.count;
  const std::vector<float>& across = p.bristles.across;
  constexpr int kBins = 64;
  std::array<uint16_t, kBins + 1> first{};
  for (int bin = 0, i = 0; bin <= kBins; ++bin) {
    while (size_t(i) < n && across[i] < -1 + 2.0f * bin / kBins) ++i;
    first[bin] = uint16_t(i);
  }
  auto lower = [&](float value) {
    // (value + 1) clamped to >= 0 first, so the conversion truncates like floor.
    int bin = std::min(int(std::max(value + 1, 0.0f) * (kBins / 2.0f)), kBins);
    size_t i = first[bin];
    while (i > 0 && across[i - 1] >= value) --i;
    while (i < n && across[i] < value) ++i;
    return i;
  };

  for (const int32_t packed : scratch.touched) {
    const int x = box.x0 + (packed & 0xffff), y = box.y0 + (packed >> 16);
    const int at = (packed >> 16) * bw + (packed & 0xffff);
    const float dist2 = best[at];
    best[at] = INFINITY;  // ready for the next stroke
    {
      const size_t k = size_t(scratch.segment[at]);
      const float t = scratch.t[at];
      const float tc = std::clamp(t, 0.0f, 1.0f);
      const float B = lerp(p.b[k], p.b[k + 1], tc);
      const float rb = lerp(p.footprint[k], p.footprint[k + 1], tc);
      const float rm = lerp(p.model_footprint[k], p.model_footprint[k + 1], tc);
      // Bristle tracks sit inside the ellipse so the painted edge (half the model's footprint)
      // is at B.
      const float Be = std::max(0.0f, B - rm / 2);
      const float dist = std::sqrt(dist2);
      if (dist >= Be + rb) continue;  // past the outermost track's footprint
      const V2f p0 = p.position[k], d = p.position[k + 1] - p0;
      const float seg_len = p.arc[k + 1] - p.arc[k];
      const V2f e = V2f(x + 0.5f, y + 0.5f) - (p0 + d * t);
      // Signed distance across the motion, positive to the left (y is down on paper).
      const float v = (e.x * d.y - e.y * d.x) >= 0 ? dist : -dist;
      const float s = p.arc[k] + t * seg_len;
      if (slanted && (s <= 0 || s >= p.length)) continue;  // the slanted brush has no caps
      const float A = lerp(p.a[k], p.a[k + 1], tc);
      const float ink = lerp(p.ink[k], p.ink[k + 1], tc);
      const float pressure = lerp(p.pressure[k], p.pressure[k + 1], tc);
      if (pressure <= 0 || ink <= 0) continue;
      // Eq. 5.6 measures a bristle's distance from the tip against the farthest edge's: 2B
      // for a slanted brush, whose tip is on one edge; B for an upright one, tip in the middle.
      const float reach = slanted ? 2 * B : B;
      const float q = 1 / (rb * pressure * reach);  // one division for three reciprocals
      const float inv_rb = q * pressure * reach, inv_pressure = q * rb * reach;
      const float tip_scale = Be * q * rb * pressure;
      // A footprint wider than 2B spreads the same ink (the model's; then the canvas's share).
      const float coverage =
          rm == rb ? std::min(1.0f, 2 * B * inv_rb)
                   : std::min(1.0f, 2 * B / rm) * lerp(p.coverage[k], p.coverage[k + 1], tc);
      const float edge = rm == rb ? reach * inv_rb : reach / rm;
      // Only bristles whose track passes within a footprint of this pixel can touch it.
      size_t i0 = 0, i1 = n;
      if (Be > 1e-6f) {
        const float inv_be = 1 / Be;
        i0 = lower((v - rb) * inv_be), i1 = lower((v + rb) * inv_be);
      }
      // Every bristle passing over the pixel covers part of it by its footprint (bristles on
      // one track share theirs); those touching the paper with ink lay their pressure weight
      // times their load there. Overlapping footprints are averaged, so a wet brush's dense
      // tracks merge, and a bristle in a dry-out gap leaves its share of the pixel bare.
      const PixelBrush px{v,         Be,       inv_rb,       s,
                          A,         p.length, pressure,     inv_pressure,
                          tip_scale, edge,     p.dry.data(), p.dry_steps - 2};
      const BristleSums sum = sum_bristles(p.bristles, i0, i1, px);
      deposits += i1 - i0;
      if (sum.water <= 0) continue;
      const float norm = coverage / std::max(1.0f, sum.cover);
      const float laid = ink * sum.ink * norm, water = wet * sum.water * norm;
      if (target.canvas) {
        target.canvas->deposit(p.layer, x, y, laid, water);
      } else {
        const uint32_t step =
            p.start + (p.at_once ? 0u : uint32_t(std::max(0.0f, s) / target.segment_pixels));
        const float coarse = laid * p.brush.coarseness;
        target.deposits->push_back({uint32_t(y) * uint32_t(p.canvas_width) + uint32_t(x), step,
                                    uint32_t(p.layer), water, laid - coarse, coarse});
      }
    }
  }
  return deposits;
}

namespace {

// Prepares the strokes and paints them tile by tile into one target per tile.
template <typename MakeTarget>
BrushStats paint_tiles(const std::vector<Stroke>& strokes, uint64_t seed, float scale, int W, int H,
                       MakeTarget&& make_target) {
  std::vector<size_t> order(strokes.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return strokes[a].layer != strokes[b].layer ? strokes[a].layer < strokes[b].layer
                                                : strokes[a].id < strokes[b].id;
  });
  HairyBrush brush(seed, scale);
  brush.ready_footprints(strokes);
  std::vector<PreparedStroke> prepared(strokes.size());
  tbb::parallel_for(size_t(0), order.size(), [&](size_t i) {
    prepared[i] = brush.prepare(strokes[order[i]], W, H);
    prepared[i].source = uint32_t(order[i]);
  });

  // Tiles of the canvas, each with the strokes that touch it, in paint order.
  constexpr int kTile = TiledDeposits::kTile;  // the diffusion lays these tiles in parallel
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
    PaintTarget target = make_target(t);
    for (uint32_t i : tiles[t]) {
      if (target.sources)
        target.sources->push_back({uint32_t(target.deposits->size()), prepared[i].source});
      deposits[t] += brush.paint(prepared[i], box, scratch, target);
    }
  });
  BrushStats stats;
  stats.strokes = strokes.size();
  for (uint64_t d : deposits) stats.bristle_deposits += d;
  return stats;
}

}  // namespace

BrushStats paint_strokes(const std::vector<Stroke>& strokes, uint64_t seed, Canvas& canvas,
                         float scale) {
  return paint_tiles(strokes, seed, scale, canvas.width(), canvas.height(), [&](size_t) {
    return PaintTarget{&canvas, nullptr, 1};
  });
}

BrushStats paint_strokes(const std::vector<Stroke>& strokes, uint64_t seed, int W, int H,
                         float segment_pixels, TiledDeposits& deposits, bool sources, float scale) {
  deposits = TiledDeposits(W, H);
  if (sources) deposits.sources.resize(deposits.tiles.size());
  return paint_tiles(strokes, seed, scale, W, H, [&](size_t t) {
    return PaintTarget{nullptr, &deposits.tiles[t], segment_pixels,
                       sources ? &deposits.sources[t] : nullptr};
  });
}

}  // namespace tsun
