// The marks of one style's layer, in numbers (issue 15's goals): what a painter sees when naming a
// ts'un at a glance, how wide and long its marks are, which way they run, how much of the rock
// they cover, how smooth a wash is and where it is darkest. Measured on the layer of a tsun EXR
// (look_metrics.h reads it), so the tests and `tsun_look --marks LAYER` read the same numbers.
//
// Definitions (all in pixels of the frame; "terrain" = finite depth.Z):
// - a mark: an 8-connected component of the terrain's pixels where the layer > 0.1.
// - area: its pixels. boundary: the pixel edges between the mark and a pixel not in it (a
//   4-neighbour below the threshold, off the terrain or off the frame).
// - width = 2 * area / boundary (for an L x w rectangle: w L / (w + L), so w for a long bar; a
//   staircase edge counts every step, so a bar at 45 degrees reads w / sqrt 2).
// - the second moments of the mark's pixels (each a unit square: 1/12 added to both variances):
//   their principal axis is its direction, in degrees from screen horizontal folded to 0..90;
//   elongation = largest / smallest eigenvalue. length = extent of the pixel centres along that
//   axis, plus one pixel. So for an L x w rectangle, length / width = 1 + L / w.
// - per-mark figures (mean widths, lengths, length / width, directions) count the marks of at
//   least `min_area` pixels (smaller ones are specks); directions only the oriented ones among
//   them (elongation >= `min_elongation`), each mark once: a share of marks, never an average
//   of directions (half level and half upright marks are not "level on average").
// - layer-wide width = 2 * (pixels above 0.1) / (all their boundary edges): the figure,
//   over every mark, specks included.
// - near marks: the counted marks whose mean depth is within the nearest 40% of the terrain's
//   pixels; near_length: the length of the near mark in which half their pixels are reached,
//   longest first (half the near ink lies in marks at least this long: a few specks do not
//   shorten it as they do the plain median).
// - cover = share of the terrain's pixels with the layer above 0.1.
// - smoothness = mean |L - blur(L)| / mean |L| over the terrain, blur = a 3x3 box applied twice,
//   each box the mean of the terrain's pixels in the window (the paper beyond the silhouette is
//   not the wash's roughness).
// - silhouette: the terrain's top contour is, per column, its topmost terrain pixel (a column
//   whose top pixel is terrain has no sky in the frame and no contour; a column with no terrain
//   is sky all the way). A terrain pixel's distance to the sky is the 2D distance to the nearest
//   sky pixel above a contour (so the steep sides of a peak are near it too). With band N =
//   max(2, round(height / 54)) (10 px at 540 lines): near = distance <= N, far = 2N < distance
//   <= 6N; ratio = mean min(L, 1) near / far. Only pixels of the form whose silhouette it is
//   count: those whose depth is within 10% of the contour pixel's of their nearest sky column (a
//   nearer ridge below a far range has a silhouette of its own, and its own tone). The same over
//   the steep sides only: pixels whose nearest sky column has a contour steeper than 45 degrees (it
//   drops more than 2N over the columns N either side); steep_to_level = the steep sides' near mean
//   / the rest's near mean (below 1 where a wash darkens down each column only: inside a steep
//   side, near the sky in 2D but far below its column's top, it stays pale).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "look_metrics.h"

namespace tsun::look {

struct Mark {
  int area = 0, boundary = 0;
  double width = 0;       // 2 * area / boundary
  double length = 0;      // along the principal axis
  double direction = 0;   // degrees from screen horizontal, 0..90
  double elongation = 1;  // largest / smallest eigenvalue of the second moments
  double cx = 0, cy = 0;  // centroid
  double mean_depth = 0;  // of its pixels
};

struct MarkOptions {
  float threshold = 0.1f;
  int min_area = 8;             // smaller marks are specks: not in the per-mark figures
  double min_elongation = 2.0;  // a clear orientation
  double near_share = 0.4;      // near marks: mean depth within the nearest 40% of the terrain
  double horizontal_deg = 15, vertical_deg = 30;
};

struct Silhouette {
  int band = 0;  // N, pixels
  double near = 0, far = 0, ratio = 0;
  double steep_near = 0, steep_far = 0, steep_ratio = 0;
  double steep_to_level = 0;  // mean near the sky on the steep sides / on the rest of the contour
  size_t near_pixels = 0, far_pixels = 0, steep_near_pixels = 0, steep_far_pixels = 0;
};

struct MarkMetrics {
  size_t marks = 0;     // every component
  size_t counted = 0;   // area >= min_area
  size_t oriented = 0;  // counted, elongation >= min_elongation
  size_t near_counted = 0;
  double cover = 0;
  double layer_width = NAN;       // the width: 2 * all pixels / all boundary edges
  double mean_width = NAN;        // counted marks, weighted by area
  double mean_width_plain = NAN;  // counted marks, each once
  double median_length = NAN;     // counted marks
  double median_near_length = NAN;
  double near_length = NAN;  // near marks, by area: half their pixels in marks this long or longer
  double median_aspect = NAN;     // median of length / width over the counted marks
  double horizontal_share = NAN;  // of the oriented marks, within 15 degrees of horizontal
  double vertical_share = NAN;    // of the oriented marks, within 30 degrees of vertical
  double smoothness = NAN;
  Silhouette silhouette;
};

inline std::vector<uint8_t> terrain_mask(const std::vector<float>& depth) {
  std::vector<uint8_t> t(depth.size());
  for (size_t i = 0; i < depth.size(); ++i) t[i] = std::isfinite(depth[i]);
  return t;
}

// The marks of `layer` (W x H, row-major, y down) over the terrain, in scan order of their first
// pixel.
inline std::vector<Mark> find_marks(const std::vector<float>& layer,
                                    const std::vector<float>& depth, int W, int H,
                                    const MarkOptions& o = {}) {
  const size_t n = size_t(W) * size_t(H);
  std::vector<uint8_t> in(n, 0);
  for (size_t i = 0; i < n; ++i) in[i] = std::isfinite(depth[i]) && layer[i] > o.threshold;
  std::vector<uint8_t> seen(n, 0);
  std::vector<size_t> stack, pixels;
  std::vector<Mark> marks;
  for (size_t start = 0; start < n; ++start) {
    if (!in[start] || seen[start]) continue;
    pixels.clear();
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const size_t p = stack.back();
      stack.pop_back();
      pixels.push_back(p);
      const int x = int(p % size_t(W)), y = int(p / size_t(W));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = x + dx, qy = y + dy;
          if ((dx || dy) && qx >= 0 && qy >= 0 && qx < W && qy < H) {
            const size_t q = size_t(qy) * size_t(W) + size_t(qx);
            if (in[q] && !seen[q]) seen[q] = 1, stack.push_back(q);
          }
        }
    }
    Mark m;
    m.area = int(pixels.size());
    double sx = 0, sy = 0, sz = 0;
    for (size_t p : pixels) {
      const int x = int(p % size_t(W)), y = int(p / size_t(W));
      sx += x, sy += y, sz += depth[p];
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k)
        m.boundary += nx[k] < 0 || ny[k] < 0 || nx[k] >= W || ny[k] >= H ||
                      !in[size_t(ny[k]) * size_t(W) + size_t(nx[k])];
    }
    m.cx = sx / m.area, m.cy = sy / m.area, m.mean_depth = sz / m.area;
    m.width = m.boundary > 0 ? 2.0 * m.area / m.boundary : 0;
    double xx = 1.0 / 12, yy = 1.0 / 12, xy = 0;
    for (size_t p : pixels) {
      const double dx = double(p % size_t(W)) - m.cx, dy = double(p / size_t(W)) - m.cy;
      xx += dx * dx / m.area, yy += dy * dy / m.area, xy += dx * dy / m.area;
    }
    const double mid = (xx + yy) / 2, half = std::sqrt((xx - yy) * (xx - yy) / 4 + xy * xy);
    m.elongation = (mid + half) / std::max(mid - half, 1e-12);
    const double theta = 0.5 * std::atan2(2 * xy, xx - yy);  // radians, -pi/2..pi/2
    m.direction = std::min(90.0, std::abs(theta) * 180.0 / std::numbers::pi);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t p : pixels) {
      const double t = (double(p % size_t(W)) - m.cx) * std::cos(theta) +
                       (double(p / size_t(W)) - m.cy) * std::sin(theta);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    m.length = hi - lo + 1;
    marks.push_back(m);
  }
  return marks;
}

// mean |L - blur(L)| / mean |L| over the terrain (see the top of the file).
inline double smoothness(const std::vector<float>& layer, const std::vector<float>& depth, int W,
                         int H) {
  const std::vector<uint8_t> t = terrain_mask(depth);
  auto box = [&](const std::vector<double>& v) {
    std::vector<double> out(v.size(), 0);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const size_t i = size_t(y) * size_t(W) + size_t(x);
        if (!t[i]) continue;
        double s = 0;
        int c = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
            const size_t q = size_t(qy) * size_t(W) + size_t(qx);
            if (t[q]) s += v[q], ++c;
          }
        out[i] = s / c;
      }
    return out;
  };
  std::vector<double> l(layer.begin(), layer.end());
  const std::vector<double> blurred = box(box(l));
  double diff = 0, mag = 0;
  for (size_t i = 0; i < l.size(); ++i)
    if (t[i]) diff += std::abs(l[i] - blurred[i]), mag += std::abs(l[i]);
  return mag > 0 ? diff / mag : NAN;
}

// Where the layer is darkest: near the terrain's top contour or farther down (see the top).
inline Silhouette silhouette_tone(const std::vector<float>& layer, const std::vector<float>& depth,
                                  int W, int H) {
  Silhouette s;
  s.band = std::max(2, int(std::lround(H / 54.0)));
  const int N = s.band, R = 6 * N;
  std::vector<int> top(size_t(W), H);  // first terrain row per column (H: none)
  for (int x = 0; x < W; ++x)
    for (int y = 0; y < H; ++y)
      if (std::isfinite(depth[size_t(y) * size_t(W) + size_t(x)])) {
        top[size_t(x)] = y;
        break;
      }
  std::vector<uint8_t> steep(size_t(W), 0);
  for (int x = 0; x < W; ++x) {
    const int a = std::max(0, x - N), b = std::min(W - 1, x + N);
    steep[size_t(x)] = b > a && std::abs(top[size_t(b)] - top[size_t(a)]) > (b - a);
  }
  double near = 0, far = 0, snear = 0, sfar = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = size_t(y) * size_t(W) + size_t(x);
      if (!std::isfinite(depth[i])) continue;
      long best = std::numeric_limits<long>::max();
      int best_x = -1;
      for (int c = std::max(0, x - R); c <= std::min(W - 1, x + R); ++c) {
        if (top[size_t(c)] == 0) continue;  // terrain up to the frame's top: no sky seen
        const long dx = c - x, dy = std::max(0, y - top[size_t(c)] + 1);
        const long d2 = dx * dx + dy * dy;
        if (d2 < best) best = d2, best_x = c;
      }
      if (best_x < 0) continue;
      // Only the form whose silhouette it is: a nearer ridge below it has its own.
      const int t = top[size_t(best_x)];
      if (t < H) {
        const float dc = depth[size_t(t) * size_t(W) + size_t(best_x)];
        if (std::abs(depth[i] - dc) > 0.1f * dc) continue;
      }
      const double d = std::sqrt(double(best)), v = std::min(layer[i], 1.0f);
      const bool is_near = d <= N, is_far = d > 2 * N && d <= R;
      if (is_near) near += v, ++s.near_pixels;
      if (is_far) far += v, ++s.far_pixels;
      if (steep[size_t(best_x)]) {
        if (is_near) snear += v, ++s.steep_near_pixels;
        if (is_far) sfar += v, ++s.steep_far_pixels;
      }
    }
  auto ratio = [](double a, double b) { return b > 0 ? a / b : (a > 0 ? INFINITY : NAN); };
  s.near = s.near_pixels ? near / double(s.near_pixels) : NAN;
  s.far = s.far_pixels ? far / double(s.far_pixels) : NAN;
  s.steep_near = s.steep_near_pixels ? snear / double(s.steep_near_pixels) : NAN;
  s.steep_far = s.steep_far_pixels ? sfar / double(s.steep_far_pixels) : NAN;
  s.ratio = ratio(s.near, s.far);
  s.steep_ratio = ratio(s.steep_near, s.steep_far);
  const size_t level = s.near_pixels - s.steep_near_pixels;
  s.steep_to_level = ratio(s.steep_near, level ? (near - snear) / double(level) : NAN);
  return s;
}

inline double median_of(std::vector<double> v) {
  if (v.empty()) return NAN;
  const size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(k), v.end());
  if (v.size() % 2) return v[k];
  return (v[k] + *std::max_element(v.begin(), v.begin() + long(k))) / 2;
}

inline MarkMetrics measure_marks(const std::vector<float>& layer, const std::vector<float>& depth,
                                 int W, int H, const MarkOptions& o = {}) {
  MarkMetrics m;
  const std::vector<Mark> marks = find_marks(layer, depth, W, H, o);
  m.marks = marks.size();
  std::vector<float> depths;
  for (float d : depth)
    if (std::isfinite(d)) depths.push_back(d);
  const double near_depth = depths.empty() ? NAN : quantile(depths, o.near_share);
  double pixels = 0, edges = 0, weighted = 0, counted_area = 0, plain = 0;
  size_t level = 0, upright = 0;
  std::vector<double> lengths, near_lengths, aspects;
  std::vector<std::pair<double, int>> near_by_length;  // (length, area)
  for (const Mark& k : marks) {
    pixels += k.area, edges += k.boundary;
    if (k.area < o.min_area) continue;
    ++m.counted;
    weighted += k.width * k.area, counted_area += k.area, plain += k.width;
    lengths.push_back(k.length);
    if (k.width > 0) aspects.push_back(k.length / k.width);
    if (k.mean_depth <= near_depth)
      near_lengths.push_back(k.length), near_by_length.emplace_back(k.length, k.area);
    if (k.elongation < o.min_elongation) continue;
    ++m.oriented;
    level += k.direction <= o.horizontal_deg;
    upright += k.direction >= 90 - o.vertical_deg;
  }
  m.near_counted = near_lengths.size();
  m.cover = depths.empty() ? 0 : pixels / double(depths.size());
  if (edges > 0) m.layer_width = 2 * pixels / edges;
  if (m.counted) m.mean_width = weighted / counted_area, m.mean_width_plain = plain / m.counted;
  m.median_length = median_of(lengths);
  m.median_near_length = median_of(near_lengths);
  m.median_aspect = median_of(aspects);
  std::sort(near_by_length.rbegin(), near_by_length.rend());
  double near_area = 0, acc = 0;
  for (const auto& [length, area] : near_by_length) near_area += area;
  for (const auto& [length, area] : near_by_length)
    if ((acc += area) >= near_area / 2) {
      m.near_length = length;
      break;
    }
  if (m.oriented)
    m.horizontal_share = double(level) / double(m.oriented),
    m.vertical_share = double(upright) / double(m.oriented);
  m.smoothness = smoothness(layer, depth, W, H);
  m.silhouette = silhouette_tone(layer, depth, W, H);
  return m;
}

inline MarkMetrics measure_marks(const Frame& f, const std::string& layer,
                                 const MarkOptions& o = {}) {
  auto it = f.layers.find(layer);
  if (it == f.layers.end()) throw std::runtime_error("the frame has no layer " + layer);
  return measure_marks(it->second, f.depth, f.width, f.height, o);
}

// One JSON object (no file name: the caller adds what it needs). NaN (nothing to measure) is null.
inline std::string marks_json(const MarkMetrics& m) {
  std::ostringstream s;
  s << std::setprecision(4);
  auto num = [&](double v) -> std::ostringstream& {
    if (std::isfinite(v))
      s << v;
    else
      s << "null";
    return s;
  };
  s << "{\"marks\": " << m.marks << ", \"counted\": " << m.counted
    << ", \"oriented\": " << m.oriented << ", \"cover\": ";
  num(m.cover) << ", \"layer_width\": ";
  num(m.layer_width) << ", \"mean_width\": ";
  num(m.mean_width) << ", \"mean_width_plain\": ";
  num(m.mean_width_plain) << ", \"median_length\": ";
  num(m.median_length) << ", \"median_near_length\": ";
  num(m.median_near_length) << ", \"near_length\": ";
  num(m.near_length) << ", \"near_counted\": " << m.near_counted << ", \"median_aspect\": ";
  num(m.median_aspect) << ", \"horizontal_share\": ";
  num(m.horizontal_share) << ", \"vertical_share\": ";
  num(m.vertical_share) << ", \"smoothness\": ";
  num(m.smoothness) << ", \"silhouette\": {\"band\": " << m.silhouette.band << ", \"near\": ";
  num(m.silhouette.near) << ", \"far\": ";
  num(m.silhouette.far) << ", \"ratio\": ";
  num(m.silhouette.ratio) << ", \"steep_near\": ";
  num(m.silhouette.steep_near) << ", \"steep_far\": ";
  num(m.silhouette.steep_far) << ", \"steep_ratio\": ";
  num(m.silhouette.steep_ratio) << ", \"steep_to_level\": ";
  num(m.silhouette.steep_to_level)
      << ", \"steep_near_pixels\": " << m.silhouette.steep_near_pixels << "}}";
  return s.str();
}

}  // namespace tsun::look
