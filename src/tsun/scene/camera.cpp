#include "tsun/scene/camera.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tsun/terrain/mesh.h"

namespace tsun {
namespace {

struct Sample {
  V3d position, look_at;
  double fov;
};

Sample sample_of(const CameraKey& k) {
  return {k.position, k.look_at, k.fov};
}

template <typename T>
T hermite(const T& p0, const T& p1, const T& m0, const T& m1, double t, double h) {
  double t2 = t * t, t3 = t2 * t;
  return p0 * (2 * t3 - 3 * t2 + 1) + m0 * (h * (t3 - 2 * t2 + t)) + p1 * (-2 * t3 + 3 * t2) +
         m1 * (h * (t3 - t2));
}

}  // namespace

CameraPose interpolate_camera(const std::vector<CameraKey>& unsorted, double frame) {
  std::vector<CameraKey> keys = unsorted;
  std::sort(keys.begin(), keys.end(),
            [](const auto& a, const auto& b) { return a.frame < b.frame; });
  if (frame <= keys.front().frame)
    return {keys.front().position, keys.front().look_at, keys.front().fov};
  if (frame >= keys.back().frame)
    return {keys.back().position, keys.back().look_at, keys.back().fov};
  size_t i = 0;
  while (keys[i + 1].frame < frame) ++i;
  const size_t n = keys.size();
  // Tangent at key k, in units per frame: a centred difference, one-sided at the ends.
  auto tangent = [&](size_t k) {
    size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, n - 1);
    double df = keys[b].frame - keys[a].frame;
    Sample sa = sample_of(keys[a]), sb = sample_of(keys[b]);
    return Sample{(sb.position - sa.position) / df, (sb.look_at - sa.look_at) / df,
                  (sb.fov - sa.fov) / df};
  };
  Sample p0 = sample_of(keys[i]), p1 = sample_of(keys[i + 1]);
  Sample m0 = tangent(i), m1 = tangent(i + 1);
  double h = keys[i + 1].frame - keys[i].frame;
  double t = (frame - keys[i].frame) / h;
  CameraPose pose;
  pose.position = hermite(p0.position, p1.position, m0.position, m1.position, t, h);
  pose.look_at = hermite(p0.look_at, p1.look_at, m0.look_at, m1.look_at, t, h);
  pose.fov = std::clamp(hermite(p0.fov, p1.fov, m0.fov, m1.fov, t, h), 0.1, 179.0);
  return pose;
}

// The default framing ---------------------------------------------------------------------------
namespace {

constexpr float kNone = -std::numeric_limits<float>::infinity();

// The search (see default_camera in camera.h).
constexpr int kGridCells = 128;       // the top-down copy's cells along the terrain's long side
constexpr double kPixels = 2400;      // the size of the picture candidates are scored on
constexpr double kCover = 0.88;       // the terrain's best share of the frame: the sky is a strip
constexpr double kLeastCover = 0.74;  // and below this share a frame is much worse
constexpr int kSides = 16;            // directions from the summit to the eye, the south first
constexpr double kDistances[] = {0.04, 0.06, 0.09, 0.13, 0.19, 0.27, 0.38, 0.55};  // x long side
constexpr double kHeights[] = {0.03, 0.08, 0.16, 0.3};  // the eye over the ground, x the summit's
constexpr size_t kKeptEyes = 12;     // the eyes the first round keeps for the second
constexpr int kBins[] = {160, 320};  // directions a skyline has in the first and second rounds
constexpr double kDiagonals[] = {30, 38, 46, 55, 65, 76};   // diagonal fields of view, degrees
constexpr double kSummitX[] = {0, -0.3, 0.3, -0.55, 0.55};  // the summit across the frame (NDC)
constexpr double kSummitY[] = {0.4, 0.5};                   // and up it: 30% and 25% from the top
constexpr double kAbove = 0.3;  // what terrain higher in the frame than the summit costs
constexpr double kFootY[] = {-0.95, -0.7};  // fields of view that put the mountain's foot here
constexpr double kNear = 0.35;    // terrain nearer than this share of the summit's distance...
constexpr double kNearUp = 0.15;  // ...may fill this share of the frame's upper half
constexpr double kFar = 0.6;      // the summit's massif: from this share of its distance on...
constexpr double kDeep = 0.4;     // ...forms the skyline across this share of the frame at least
constexpr double kEyeUp = 0.45;   // the eye's highest, from the terrain's low to the summit

// The terrain seen from straight above on a coarse grid: in each cell the surface's height at
// the cell's centre (the highest of the triangles over it; where none is, the highest vertex in
// the cell) and the highest vertex in it, for the ground under an eye; kNone where there is no
// terrain. Centre heights, not the highest in a cell: those would raise every slope near the eye
// by up to a cell's relief and promise more terrain in the frame than there is.
struct TopGrid {
  int nx = 0, nz = 0;
  double x0 = 0, z0 = 0, cell = 1;
  std::vector<float> h, peak;
  float at(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx && j < nz ? h[size_t(j) * nx + i] : kNone;
  }
  float peak_at(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx && j < nz ? peak[size_t(j) * nx + i] : kNone;
  }
  int col(double x) const { return int(std::floor((x - x0) / cell)); }
  int row(double z) const { return int(std::floor((z - z0) / cell)); }
  // Bilinear between the centres of the cells around (x, z) that have terrain.
  double height(double x, double z) const {
    const double fx = (x - x0) / cell - 0.5, fz = (z - z0) / cell - 0.5;
    const int i = int(std::floor(fx)), j = int(std::floor(fz));
    const double u = fx - i, v = fz - j;
    double sum = 0, weight = 0;
    for (int k = 0; k < 4; ++k) {
      const float value = at(i + (k & 1), j + (k >> 1));
      const double w = (k & 1 ? u : 1 - u) * (k >> 1 ? v : 1 - v);
      if (value != kNone && w > 0) sum += w * value, weight += w;
    }
    return weight > 0 ? sum / weight : kNone;
  }
  // The highest of each kBlock x kBlock cells and the cells around them, so nothing between
  // the centres inside a block rises above it.
  static constexpr int kBlock = 8;
  int nbx = 0, nbz = 0;
  std::vector<float> block_max;
  float block_at(int bi, int bj) const {
    return bi >= 0 && bj >= 0 && bi < nbx && bj < nbz ? block_max[size_t(bj) * nbx + bi] : kNone;
  }
  void make_blocks() {
    nbx = (nx + kBlock - 1) / kBlock, nbz = (nz + kBlock - 1) / kBlock;
    block_max.assign(size_t(nbx) * nbz, kNone);
    for (int j = 0; j < nz; ++j)
      for (int i = 0; i < nx; ++i) {
        const float v = at(i, j);
        if (v == kNone) continue;
        for (int bj = (j - 1) / kBlock; bj <= (j + 1) / kBlock; ++bj)
          for (int bi = (i - 1) / kBlock; bi <= (i + 1) / kBlock; ++bi)
            if (bi >= 0 && bj >= 0 && bi < nbx && bj < nbz) {
              float& m = block_max[size_t(bj) * nbx + bi];
              m = std::max(m, v);
            }
      }
  }
};

// The grid at half the resolution: the mean of each two by two centres, the highest vertex.
TopGrid halved(const TopGrid& g) {
  TopGrid h;
  h.nx = (g.nx + 1) / 2, h.nz = (g.nz + 1) / 2;
  h.x0 = g.x0, h.z0 = g.z0, h.cell = 2 * g.cell;
  h.h.assign(size_t(h.nx) * h.nz, kNone);
  h.peak.assign(h.h.size(), kNone);
  for (int j = 0; j < h.nz; ++j)
    for (int i = 0; i < h.nx; ++i) {
      double sum = 0;
      int n = 0;
      float& peak = h.peak[size_t(j) * h.nx + i];
      for (int k = 0; k < 4; ++k) {
        const float v = g.at(2 * i + (k & 1), 2 * j + (k >> 1));
        if (v != kNone) sum += v, ++n;
        peak = std::max(peak, g.peak_at(2 * i + (k & 1), 2 * j + (k >> 1)));
      }
      if (n) h.h[size_t(j) * h.nx + i] = float(sum / n);
    }
  h.make_blocks();
  return h;
}

TopGrid top_grid(const TriangleMesh& mesh, int cells) {
  V3f lo = mesh.positions[0], hi = lo;
  for (const V3f& p : mesh.positions) {
    lo = V3f(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
    hi = V3f(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
  }
  TopGrid g;
  const double dx = hi.x - lo.x, dz = hi.z - lo.z;
  g.cell = std::max({dx, dz, 1e-9}) / cells;
  g.nx = std::clamp(int(std::ceil(dx / g.cell)), 1, cells);
  g.nz = std::clamp(int(std::ceil(dz / g.cell)), 1, cells);
  g.x0 = lo.x;
  g.z0 = lo.z;
  g.h.assign(size_t(g.nx) * g.nz, kNone);
  g.peak.assign(g.h.size(), kNone);
  auto cell_of = [&](const V3f& p) {
    return size_t(std::clamp(g.row(p.z), 0, g.nz - 1)) * g.nx + std::clamp(g.col(p.x), 0, g.nx - 1);
  };
  for (const V3f& p : mesh.positions) {
    float& c = g.peak[cell_of(p)];
    c = std::max(c, p.y);
  }
  // The surface at the cells' centres.
  const auto& P = mesh.positions;
  for (const auto& t : mesh.triangles) {
    const V3f &a = P[t[0]], &b = P[t[1]], &c = P[t[2]];
    const double area = double(b.x - a.x) * (c.z - a.z) - double(c.x - a.x) * (b.z - a.z);
    if (!(std::abs(area) > 0)) continue;
    auto first = [&](float v, double o) { return int(std::ceil((v - o) / g.cell - 0.5)); };
    auto last = [&](float v, double o) { return int(std::floor((v - o) / g.cell - 0.5)); };
    const int i0 = std::max(0, first(std::min({a.x, b.x, c.x}), g.x0));
    const int i1 = std::min(g.nx - 1, last(std::max({a.x, b.x, c.x}), g.x0));
    const int j0 = std::max(0, first(std::min({a.z, b.z, c.z}), g.z0));
    const int j1 = std::min(g.nz - 1, last(std::max({a.z, b.z, c.z}), g.z0));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double px = g.x0 + (i + 0.5) * g.cell, pz = g.z0 + (j + 0.5) * g.cell;
        const double w0 = ((b.x - px) * (c.z - pz) - (c.x - px) * (b.z - pz)) / area;
        const double w1 = ((c.x - px) * (a.z - pz) - (a.x - px) * (c.z - pz)) / area;
        const double w2 = 1 - w0 - w1;
        if (w0 >= -1e-9 && w1 >= -1e-9 && w2 >= -1e-9) {
          float& v = g.h[size_t(j) * g.nx + i];
          v = std::max(v, float(w0 * a.y + w1 * b.y + w2 * c.y));
        }
      }
  }
  for (size_t k = 0; k < g.h.size(); ++k)
    if (g.h[k] == kNone) g.h[k] = g.peak[k];
  g.make_blocks();
  return g;
}

// A cheap monotonic stand-in for the angle of (x, z) around the vertical, in [0, 4).
double pseudo_angle(double x, double z) {
  if (z >= 0) return x >= 0 ? z / (x + z + 1e-300) : 1 - x / (-x + z);
  return x < 0 ? 2 - z / (-x - z) : 3 + x / (x - z);
}
// A direction (x, z), not of unit length, with that pseudo-angle.
V2d pseudo_direction(double p) {
  p = std::fmod(p + 8, 4.0);
  const int q = std::clamp(int(std::floor(p)), 0, 3);
  const double r = p - q;
  switch (q) {
    case 0:
      return V2d(1 - r, r);
    case 1:
      return V2d(-r, 1 - r);
    case 2:
      return V2d(-(1 - r), -r);
    default:
      return V2d(r, -(1 - r));
  }
}

// How high the terrain rises around an eye, in the directions within kSkylineHalfAngle of the
// way it looks: in each, the largest tangent of the elevation angle at which the eye sees the
// terrain. For a height field seen from above its ground, a ray meets the terrain if and only if
// it climbs no steeper than that in its direction (along the ray's vertical plane the surface
// starts below the eye and is continuous), so this decides every pixel of every frame from the
// eye. Directions are binned by pseudo-angle, which needs no trigonometry per pixel.
constexpr double kSkylineHalfAngle = 64 * M_PI / 180;

struct Skyline {
  double first = 0, width = 1;  // pseudo-angle of the first bin's start, and of a bin
  std::vector<float> rise;
  std::vector<float> near_rise;  // the same for the terrain nearer than a distance
  std::vector<float> reach;      // how far away the terrain is that rises highest
  int bin(double x, double z) const {
    const double p = std::fmod(pseudo_angle(x, z) - first + 8, 4.0) / width;
    return p >= 0 && p < rise.size() ? int(p) : int(rise.size());  // past the last: outside
  }
  // 0: sky, 1: terrain, 2: terrain nearer than the near distance.
  int sees(const V3d& d) const {
    const int b = bin(d.x, d.z);
    if (b >= int(rise.size())) return 0;
    const double y = d.y / std::sqrt(d.x * d.x + d.z * d.z);
    return y <= near_rise[b] ? 2 : y <= rise[b] ? 1 : 0;
  }
};

// `top`: the terrain's highest point; `bins`: how many directions; `near`: the near distance.
Skyline skyline(const TopGrid& g, const V3d& eye, const V3d& ahead, double top, int bins,
                double near) {
  Skyline sky;
  sky.rise.assign(bins, kNone);
  sky.near_rise.assign(bins, kNone);
  sky.reach.assign(bins, 0);
  auto turned = [&](double angle) {  // the direction `angle` from ahead, counterclockwise in (x, z)
    const double c = std::cos(angle), s = std::sin(angle);
    return pseudo_angle(ahead.x * c - ahead.z * s, ahead.x * s + ahead.z * c);
  };
  sky.first = turned(-kSkylineHalfAngle);
  const double span = std::fmod(turned(kSkylineHalfAngle) - sky.first + 8, 4.0);
  sky.width = span / bins;
  const double x_lo = g.x0, x_hi = g.x0 + g.nx * g.cell, z_lo = g.z0, z_hi = g.z0 + g.nz * g.cell;
  const double block = TopGrid::kBlock * g.cell;
  for (int b = 0; b < bins; ++b) {
    V2d d = pseudo_direction(sky.first + (b + 0.5) * sky.width);
    d /= d.length();
    // As far as the grid's edge, in steps finer near the eye, where the angles change fast.
    double s_max = 1e300;
    if (d.x != 0) s_max = std::min(s_max, ((d.x > 0 ? x_hi : x_lo) - eye.x) / d.x);
    if (d.y != 0) s_max = std::min(s_max, ((d.y > 0 ? z_hi : z_lo) - eye.z) / d.y);
    float best = kNone, near_best = kNone, reach = 0;
    bool past_near = false;
    for (double s = 0.25 * g.cell; s <= s_max;) {
      if (!past_near && s >= near) near_best = best, past_near = true;
      if (best != kNone && best * s >= top - eye.y) break;  // nothing farther can rise higher
      const double x = eye.x + d.x * s, z = eye.z + d.y * s;
      if (best != kNone && s > 2 * g.cell) {
        // Past the whole block the ray is in when nothing in it can rise above the best yet.
        const int bi = int(std::floor((x - g.x0) / block)),
                  bj = int(std::floor((z - g.z0) / block));
        const double bx = g.x0 + (d.x > 0 ? bi + 1 : bi) * block;
        const double bz = g.z0 + (d.y > 0 ? bj + 1 : bj) * block;
        double exit = s_max + g.cell;
        if (d.x != 0) exit = std::min(exit, (bx - eye.x) / d.x);
        if (d.y != 0) exit = std::min(exit, (bz - eye.z) / d.y);
        const float m = g.block_at(bi, bj);
        if (m == kNone || m - eye.y <= best * (best >= 0 ? s : exit)) {
          s = std::max(exit, s) + 1e-3 * g.cell;
          continue;
        }
      }
      const double h = g.height(x, z);
      if (h != kNone && float((h - eye.y) / s) > best)
        best = float((h - eye.y) / s), reach = float(s);
      s += s < 2 * g.cell ? 0.25 * g.cell : 0.6 * g.cell;
    }
    sky.rise[b] = best;
    sky.near_rise[b] = past_near ? near_best : best;
    sky.reach[b] = reach;
  }
  return sky;
}

// Whether the line from the eye to the summit clears the terrain (the summit's own cells apart).
bool in_sight(const TopGrid& g, const V3d& eye, const V3d& summit) {
  const double dx = summit.x - eye.x, dz = summit.z - eye.z, length = std::hypot(dx, dz);
  const int n = int(std::ceil(length / (0.5 * g.cell)));
  for (int k = 1; k < n; ++k) {
    const double t = double(k) / n;
    if ((1 - t) * length < 1.5 * g.cell) break;
    if (g.height(eye.x + t * dx, eye.z + t * dz) > eye.y + t * (summit.y - eye.y)) return false;
  }
  return true;
}

// The pose at `eye`, the picture's up the world's, whose picture puts `target` at (sx, sy) in
// normalised device coordinates (x right, y up, -1 to 1).
CameraPose aim(const V3d& eye, const V3d& target, double fov, double aspect, double sx, double sy) {
  const double ty = std::tan(fov * M_PI / 360), tx = ty * aspect;
  const V3d u = V3d(sx * tx, sy * ty, -1).normalized();  // the target's direction, camera space
  const V3d d = (target - eye).normalized();
  // The pitch (about the camera's X) that gives u the height of d: u.y cos - u.z sin = d.y.
  const double a = u.y, b = -u.z, r = std::hypot(a, b);
  const double pitch = std::atan2(b, a) - std::acos(std::clamp(d.y / r, -1.0, 1.0));
  // Then the turn about the vertical that brings u round to d.
  const double ux = u.x, uz = u.y * std::sin(pitch) + u.z * std::cos(pitch);
  const double turn = std::atan2(d.x, -d.z) - std::atan2(ux, -uz);
  const V3d forward(std::cos(pitch) * std::sin(turn), std::sin(pitch),
                    -std::cos(pitch) * std::cos(turn));
  return {eye, eye + forward * (target - eye).length(), fov};
}

// How a frame from the eye reads, on a w x h picture: the terrain's share of it, the near
// terrain's share of its upper half, and the share of sky below the horizon (seen past the
// terrain's bare edge).
struct Reading {
  double cover = 0, near = 0, hole = 0, above = 0;
  double deep = 0;  // the share of columns whose skyline is as far as `far` or farther
};

// `top_row`: the rows above it are the summit's sky; `above` is the terrain's share of them.
Reading read_frame(const Skyline& sky, const CameraPose& pose, double aspect, int w, int h,
                   int top_row, double far) {
  const V3d forward = (pose.look_at - pose.position).normalized();
  const V3d right = forward.cross(V3d(0, 1, 0)).normalized(), up = right.cross(forward);
  const double ty = std::tan(pose.fov * M_PI / 360), tx = ty * aspect;
  size_t covered = 0, near = 0, hole = 0, above = 0, deep = 0;
  for (int y = 0; y < h; ++y) {
    const V3d row = forward + up * ((1 - 2 * (y + 0.5) / h) * ty);
    for (int x = 0; x < w; ++x) {
      const V3d d = row + right * ((2 * (x + 0.5) / w - 1) * tx);
      const int seen = sky.sees(d);
      covered += seen > 0;
      near += seen == 2 && 2 * y < h;
      hole += !seen && d.y < 0;
      above += seen && y < top_row;
      if (y == top_row) {
        const int b = sky.bin(d.x, d.z);
        deep += b < int(sky.reach.size()) && sky.reach[b] >= far;
      }
    }
  }
  const double n = double(w) * h;
  return {covered / n, near / (double(w) * (h / 2)), hole / n,
          top_row > 0 ? above / (double(w) * top_row) : 0, double(deep) / w};
}

// The vertical field of view and the frame's pitch that put two points straight above each
// other in front of the eye, at elevations (radians) `top` and `bottom`, at heights `top_y` and
// `bottom_y` up the frame (NDC). Degrees, clamped to a sensible range.
double fov_between(double top, double bottom, double top_y, double bottom_y) {
  // The pitch p where tan(top - p) / top_y = tan(p - bottom) / -bottom_y: one side falls with
  // p and the other rises, so bisect between the two elevations.
  double lo = bottom, hi = top;
  for (int i = 0; i < 60; ++i) {
    const double p = (lo + hi) / 2;
    (std::tan(top - p) / top_y > std::tan(p - bottom) / -bottom_y ? lo : hi) = p;
  }
  const double t = std::tan(top - (lo + hi) / 2) / top_y;
  return std::clamp(360 / M_PI * std::atan(t), 6.0, 80.0);
}

// For a terrain too small to stand on: a three-quarter view from the south (30 degrees up,
// turned 30 degrees to the east) that fits the whole bounding box in the frame.
CameraPose box_framing(const TriangleMesh& mesh, double aspect) {
  Box3f bounds;
  for (const V3f& p : mesh.positions) bounds.extendBy(p);
  const double fov = 40;
  V3d lo = to_d(bounds.min), hi = to_d(bounds.max);
  V3d centre = (lo + hi) * 0.5;
  double radius = std::max((hi - lo).length() * 0.5, 1e-6);
  const double elevation = 30 * M_PI / 180, azimuth = 30 * M_PI / 180;
  V3d dir(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
          std::cos(azimuth) * std::cos(elevation));  // from the centre towards the camera
  // The nearest distance at which all eight corners of the box land inside 90% of the frame.
  const double tan_v = std::tan(fov * M_PI / 360), tan_h = tan_v * aspect;
  auto fits = [&](double distance) {
    V3d eye = centre + dir * distance;
    V3d forward = (centre - eye).normalized();
    V3d right = forward.cross(V3d(0, 1, 0)).normalized();
    V3d up = right.cross(forward);
    for (int i = 0; i < 8; ++i) {
      V3d corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
      V3d v = corner - eye;
      double z = v.dot(forward);
      if (z <= 0 || std::abs(v.dot(right)) > 0.9 * z * tan_h ||
          std::abs(v.dot(up)) > 0.9 * z * tan_v)
        return false;
    }
    return true;
  };
  double near = 0, far = radius * 2;
  while (!fits(far)) far *= 2;
  for (int i = 0; i < 50; ++i) (fits((near + far) / 2) ? far : near) = (near + far) / 2;
  return {centre + dir * far, centre, fov};
}

}  // namespace

CameraPose default_camera(const TriangleMesh& mesh, double aspect) {
  if (mesh.triangles.empty() || mesh.positions.empty()) return {V3d(0, 0, 1), V3d(0), 40};
  aspect = std::clamp(aspect, 0.05, 20.0);
  const TopGrid grid = top_grid(mesh, kGridCells);
  // The summit: the highest vertex (the first of equals).
  size_t top = 0;
  for (size_t i = 1; i < mesh.positions.size(); ++i)
    if (mesh.positions[i].y > mesh.positions[top].y) top = i;
  const V3d summit = to_d(mesh.positions[top]);
  const double extent = grid.cell * std::max(grid.nx, grid.nz);

  // The picture every frame is read on: about kPixels pixels of the frame's shape.
  const int ph = std::max(8, int(std::lround(std::sqrt(kPixels / aspect))));
  const int pw = std::max(8, int(std::lround(ph * aspect)));

  // Where the eye may stand: on each side of the summit (the south first, then alternately
  // east and west of it), at distances from it and heights over the ground below the summit's,
  // on the terrain two cells in from its edge.
  struct Eye {
    V3d position;
    double ground;  // the terrain's height under the eye: the mountain's foot
    double azimuth;
    bool in_sight;
  };
  std::vector<Eye> eyes;
  for (int k = 0; k < kSides; ++k) {
    const int step = (k + 1) / 2 * (k % 2 ? 1 : -1);
    const double azimuth = step * 2 * M_PI / kSides;
    for (double d : kDistances)
      for (double f : kHeights) {
        V3d eye = summit + V3d(std::sin(azimuth), 0, std::cos(azimuth)) * (d * extent);
        const int i = grid.col(eye.x), j = grid.row(eye.z);
        bool inside = true;
        float ground = kNone;
        for (int dj = -2; dj <= 2 && inside; ++dj)
          for (int di = -2; di <= 2 && inside; ++di) {
            inside = grid.at(i + di, j + dj) != kNone;
            if (std::abs(di) <= 1 && std::abs(dj) <= 1)
              ground = std::max({ground, grid.at(i + di, j + dj), grid.peak_at(i + di, j + dj)});
          }
        if (!inside || !(summit.y > ground)) continue;
        eye.y = ground + f * (summit.y - ground);
        eyes.push_back({eye, ground, azimuth, in_sight(grid, eye, summit)});
      }
  }
  if (eyes.empty()) return box_framing(mesh, aspect);

  // The terrain's low: the 5th percentile of the grid's heights.
  std::vector<float> heights;
  for (float v : grid.h)
    if (v != kNone) heights.push_back(v);
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 20, heights.end());
  const double low = std::min(double(heights[heights.size() / 20]), summit.y);

  // A frame puts the summit at (x, y) with a field of view from kDiagonals, or one that puts
  // the mountain's foot (the ground's height under the eye, below the summit) at kFootY.
  struct Frame {
    double x, y;
    int fov;  // an index into kDiagonals, then kFootY
  };
  std::vector<Frame> frames;
  for (double x : kSummitX)
    for (double y : kSummitY)
      for (int k = 0; k < int(std::size(kDiagonals) + std::size(kFootY)); ++k)
        frames.push_back({x, y, k});
  auto foot_elevation = [&](const Eye& eye) {
    const V3d to = summit - eye.position;
    return std::atan2(eye.ground - eye.position.y, std::hypot(to.x, to.z));
  };
  auto pose_for = [&](const Eye& eye, const Frame& f) {
    const V3d to = summit - eye.position;
    const int n = int(std::size(kDiagonals));
    double fov;
    if (f.fov < n) {
      const double t = std::tan(kDiagonals[f.fov] * M_PI / 360) / std::sqrt(1 + aspect * aspect);
      fov = 360 / M_PI * std::atan(t);
    } else {
      fov = fov_between(std::atan2(to.y, std::hypot(to.x, to.z)), foot_elevation(eye), f.y,
                        kFootY[f.fov - n]);
    }
    return aim(eye.position, summit, fov, aspect, f.x, f.y);
  };
  // The score: the terrain's share up to kCover (a frame with no sky at all is a little worse);
  // less for near terrain high in the frame, sky below the horizon, the summit out of sight, a
  // high eye, a mountain that does not reach down the frame, looking down, and away from the
  // south.
  auto score = [&](const Eye& eye, const Skyline& sky, const Frame& f, int w, int h) {
    const CameraPose pose = pose_for(eye, f);
    const V3d to = summit - eye.position;
    const Reading r =
        read_frame(sky, pose, aspect, w, h, int(h * (1 - f.y) / 2), kFar * std::hypot(to.x, to.z));
    double s = r.cover <= kCover ? r.cover : kCover - 0.5 * (r.cover - kCover);
    s -= 2 * std::max(0.0, kLeastCover - r.cover);
    s -= std::max(0.0, r.near - kNearUp);
    s -= kAbove * r.above;
    s -= std::max(0.0, kDeep - r.deep);
    s -= 3 * r.hole;
    if (!eye.in_sight) s -= 0.3;
    s -= 0.5 * std::max(0.0, (eye.position.y - low) / (summit.y - low + 1e-30) - kEyeUp);
    const V3d forward = (pose.look_at - pose.position).normalized();
    const double pitch = std::asin(std::clamp(forward.y, -1.0, 1.0));
    const double ty = std::tan(pose.fov * M_PI / 360);
    const double foot = std::tan(foot_elevation(eye) - pitch) / ty;  // NDC, near enough
    s -= 0.3 * std::max(0.0, foot + 0.6);
    s -= 0.3 * std::max(0.0, -pitch * 180 / M_PI - 5) / 10;
    s -= 0.05 * (1 - std::cos(eye.azimuth)) / 2;
    return s;
  };
  // Every eye with the summit in the middle, on a grid of half the resolution; then the best
  // eyes with every frame. The first best wins, so the orders above break ties.
  const TopGrid coarse = halved(grid);
  auto search = [&](const TopGrid& g, int bins, int pw_, int ph_, const std::vector<size_t>& which,
                    const std::vector<size_t>& tried, std::vector<double>& best_score,
                    std::vector<size_t>& best_frame) {
    best_score.assign(which.size(), -1e9);
    best_frame.assign(which.size(), 0);
    tbb::parallel_for(size_t(0), which.size(), [&](size_t w) {
      const Eye& eye = eyes[which[w]];
      const V3d to = summit - eye.position;
      const Skyline sky =
          skyline(g, eye.position, to, summit.y, bins, kNear * std::hypot(to.x, to.z));
      for (size_t f : tried) {
        const double s = score(eye, sky, frames[f], pw_, ph_);
        if (s > best_score[w]) best_score[w] = s, best_frame[w] = f;
      }
    });
  };
  std::vector<size_t> all_eyes(eyes.size()), centred, all_frames(frames.size());
  for (size_t e = 0; e < eyes.size(); ++e) all_eyes[e] = e;
  for (size_t f = 0; f < frames.size(); ++f) {
    all_frames[f] = f;
    if (frames[f].x == 0) centred.push_back(f);
  }
  std::vector<double> first_score, best_score;
  std::vector<size_t> first_frame, best_frame;
  search(coarse, kBins[0], std::max(6, pw / 2), std::max(6, ph / 2), all_eyes, centred, first_score,
         first_frame);
  std::vector<size_t> order = all_eyes;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return first_score[a] > first_score[b]; });
  order.resize(std::min(order.size(), kKeptEyes));
  search(grid, kBins[1], pw, ph, order, all_frames, best_score, best_frame);
  size_t w = 0;
  for (size_t k = 1; k < order.size(); ++k)
    if (best_score[k] > best_score[w] || (best_score[k] == best_score[w] && order[k] < order[w]))
      w = k;
  const Eye& eye = eyes[order[w]];
  const Frame& f = frames[best_frame[w]];
  return pose_for(eye, f);
}

ViewCamera::ViewCamera(const CameraPose& pose, int width, int height, double near_clip)
    : position_(pose.position), width_(width), height_(height), near_(near_clip) {
  tan_y_ = std::tan(pose.fov * M_PI / 360);
  tan_x_ = tan_y_ * double(width) / height;
  V3d forward = (pose.look_at - pose.position).normalized();
  V3d up = pose.up.length() > 0 ? pose.up.normalized() : V3d(0, 1, 0);
  // Looking straight along up: take north (-Z) as the picture's up.
  if (std::abs(forward.dot(up)) > 0.9999) up = V3d(0, 0, -1);
  V3d right = forward.cross(up).normalized();
  V3d true_up = right.cross(forward);
  // Imath multiplies row vectors: p_world = p_camera * world_from_camera.
  world_from_camera_ =
      M44d(right.x, right.y, right.z, 0, true_up.x, true_up.y, true_up.z, 0, -forward.x, -forward.y,
           -forward.z, 0, position_.x, position_.y, position_.z, 1);
  camera_from_world_ = world_from_camera_.inverse();
  const double f = 1e7 * near_;  // a far plane for the matrix only; nothing is clipped by it
  ndc_from_camera_ = M44d(1 / tan_x_, 0, 0, 0, 0, 1 / tan_y_, 0, 0, 0, 0,
                          -(f + near_) / (f - near_), -1, 0, 0, -2 * f * near_ / (f - near_), 0);
}

}  // namespace tsun
