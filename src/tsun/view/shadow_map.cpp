#include "tsun/view/shadow_map.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace tsun {

ShadowMap::ShadowMap(const TriangleMesh& mesh, const V3d& towards_light, int size) {
  towards_ = towards_light.normalized();
  // Any frame with towards_ as its third axis.
  const V3d helper = std::abs(towards_.y) < 0.9 ? V3d(0, 1, 0) : V3d(1, 0, 0);
  right_ = helper.cross(towards_).normalized();
  up_ = towards_.cross(right_);
  const size_t n = mesh.positions.size();
  std::vector<V3d> q(n);  // (u, v, height towards the light)
  // In parallel: a min or max is the same in any order.
  struct Range {
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  };
  const Range range = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, n, 4096), Range{},
      [&](const tbb::blocked_range<size_t>& r, Range m) {
        for (size_t i = r.begin(); i < r.end(); ++i) {
          const V3d p = to_d(mesh.positions[i]);
          q[i] = V3d(p.dot(right_), p.dot(up_), p.dot(towards_));
          m.umin = std::min(m.umin, q[i].x), m.umax = std::max(m.umax, q[i].x);
          m.vmin = std::min(m.vmin, q[i].y), m.vmax = std::max(m.vmax, q[i].y);
        }
        return m;
      },
      [](Range a, const Range& b) {
        a.umin = std::min(a.umin, b.umin), a.umax = std::max(a.umax, b.umax);
        a.vmin = std::min(a.vmin, b.vmin), a.vmax = std::max(a.vmax, b.vmax);
        return a;
      });
  double umin = range.umin, umax = range.umax, vmin = range.vmin, vmax = range.vmax;
  if (n == 0) umin = umax = vmin = vmax = 0;
  cell_ = std::max({umax - umin, vmax - vmin, 1e-9}) / std::max(1, size - 2);
  u0_ = umin - cell_, v0_ = vmin - cell_;
  const int W = std::max(2, int(std::ceil((umax - umin) / cell_)) + 3);
  const int H = std::max(2, int(std::ceil((vmax - vmin) / cell_)) + 3);
  depth_ = Grid<float>(W, H, -std::numeric_limits<float>::infinity());

  // Rasterise every triangle, keeping the highest surface towards the light in each cell. Rows
  // are split into bands, each band done by one task over all triangles that touch it: a max is
  // the same in any order, so the grid is the same for any thread count.
  constexpr int kBand = 16;
  const int bands = (H + kBand - 1) / kBand;
  // Each band's triangles, in the order of the mesh: counted, then placed, by chunks of the
  // mesh in parallel (a fixed number of chunks, so the lists are the same on any thread count).
  const size_t triangles = mesh.triangles.size();
  auto band_span = [&](uint32_t t) {
    const auto& tri = mesh.triangles[t];
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < 3; ++k) lo = std::min(lo, q[tri[k]].y), hi = std::max(hi, q[tri[k]].y);
    const int b0 = std::clamp(int((lo - v0_) / cell_ - 0.5) / kBand, 0, bands - 1);
    const int b1 = std::clamp(int((hi - v0_) / cell_ + 0.5) / kBand, 0, bands - 1);
    return std::pair{b0, b1};
  };
  constexpr size_t kChunks = 64;
  auto chunk_begin = [&](size_t c) { return uint32_t(triangles * c / kChunks); };
  std::vector<size_t> at(kChunks * size_t(bands), 0);  // [chunk][band]: count, then place
  tbb::parallel_for(size_t(0), kChunks, [&](size_t c) {
    size_t* count = &at[c * size_t(bands)];
    for (uint32_t t = chunk_begin(c); t < chunk_begin(c + 1); ++t) {
      const auto [b0, b1] = band_span(t);
      for (int b = b0; b <= b1; ++b) ++count[b];
    }
  });
  std::vector<size_t> band_start(size_t(bands) + 1, 0);
  size_t total = 0;
  for (int b = 0; b < bands; ++b) {
    band_start[size_t(b)] = total;
    for (size_t c = 0; c < kChunks; ++c) {
      const size_t count = at[c * size_t(bands) + size_t(b)];
      at[c * size_t(bands) + size_t(b)] = total;
      total += count;
    }
  }
  band_start[size_t(bands)] = total;
  std::vector<uint32_t> listed(total);
  tbb::parallel_for(size_t(0), kChunks, [&](size_t c) {
    size_t* place = &at[c * size_t(bands)];
    for (uint32_t t = chunk_begin(c); t < chunk_begin(c + 1); ++t) {
      const auto [b0, b1] = band_span(t);
      for (int b = b0; b <= b1; ++b) listed[place[b]++] = t;
    }
  });
  tbb::parallel_for(0, bands, [&](int b) {
    const int y0 = b * kBand, y1 = std::min(H, y0 + kBand);
    for (size_t l = band_start[size_t(b)]; l < band_start[size_t(b) + 1]; ++l) {
      const uint32_t t = listed[l];
      const auto& tri = mesh.triangles[t];
      double x[3], y[3], z[3];
      for (int k = 0; k < 3; ++k) {
        x[k] = (q[tri[k]].x - u0_) / cell_ - 0.5;  // cell centres at integers
        y[k] = (q[tri[k]].y - v0_) / cell_ - 0.5;
        z[k] = q[tri[k]].z;
      }
      const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
      if (std::abs(area) < 1e-12) continue;
      const int xa = std::max(0, int(std::floor(std::min({x[0], x[1], x[2]}))));
      const int xb = std::min(W - 1, int(std::ceil(std::max({x[0], x[1], x[2]}))));
      const int ya = std::max(y0, int(std::floor(std::min({y[0], y[1], y[2]}))));
      const int yb = std::min(y1 - 1, int(std::ceil(std::max({y[0], y[1], y[2]}))));
      for (int cy = ya; cy <= yb; ++cy)
        for (int cx = xa; cx <= xb; ++cx) {
          // Barycentric weights; a small slack closes the cracks between neighbours.
          const double w0 = ((x[1] - cx) * (y[2] - cy) - (x[2] - cx) * (y[1] - cy)) / area;
          const double w1 = ((x[2] - cx) * (y[0] - cy) - (x[0] - cx) * (y[2] - cy)) / area;
          const double w2 = 1 - w0 - w1;
          if (w0 < -1e-6 || w1 < -1e-6 || w2 < -1e-6) continue;
          float& d = depth_.at(cx, cy);
          d = std::max(d, float(w0 * z[0] + w1 * z[1] + w2 * z[2]));
        }
    }
  });
}

double ShadowMap::lit(const V3d& p, const V3d& n) const {
  const double cx = (p.dot(right_) - u0_) / cell_ - 0.5, cy = (p.dot(up_) - v0_) / cell_ - 0.5;
  const int x = int(std::lround(cx)), y = int(std::lround(cy));
  // A surface is not its own shadow: over the cells looked at (up to 1.5 cells away) a slope
  // the light grazes rises towards it by the cells' width times tan(angle to the light).
  const double c = std::clamp(n.dot(towards_), 0.05, 1.0);
  const double h = p.dot(towards_) + cell_ * (1.5 + 3 * std::sqrt(1 - c * c) / c);
  // The cells of the 3x3 around (x, y) that are on the map.
  const int x0 = std::max(x - 1, 0), x1 = std::min(x + 1, depth_.width() - 1);
  const int y0 = std::max(y - 1, 0), y1 = std::min(y + 1, depth_.height() - 1);
  if (x0 > x1 || y0 > y1) return 1.0;
  int seen = 0;
  for (int cy = y0; cy <= y1; ++cy) {
    const float* row = depth_.row(cy);
    for (int cx = x0; cx <= x1; ++cx) seen += h >= row[cx];
  }
  return double(seen) / ((x1 - x0 + 1) * (y1 - y0 + 1));
}

}  // namespace tsun
