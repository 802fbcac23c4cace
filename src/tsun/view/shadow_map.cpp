#include "tsun/view/shadow_map.h"

#include <tbb/parallel_for.h>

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
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (size_t i = 0; i < n; ++i) {
    const V3d p = to_d(mesh.positions[i]);
    q[i] = V3d(p.dot(right_), p.dot(up_), p.dot(towards_));
    umin = std::min(umin, q[i].x), umax = std::max(umax, q[i].x);
    vmin = std::min(vmin, q[i].y), vmax = std::max(vmax, q[i].y);
  }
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
  std::vector<std::vector<uint32_t>> lists(static_cast<size_t>(bands));
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < 3; ++k) lo = std::min(lo, q[tri[k]].y), hi = std::max(hi, q[tri[k]].y);
    const int b0 = std::clamp(int((lo - v0_) / cell_ - 0.5) / kBand, 0, bands - 1);
    const int b1 = std::clamp(int((hi - v0_) / cell_ + 0.5) / kBand, 0, bands - 1);
    for (int b = b0; b <= b1; ++b) lists[size_t(b)].push_back(t);
  }
  tbb::parallel_for(0, bands, [&](int b) {
    const int y0 = b * kBand, y1 = std::min(H, y0 + kBand);
    for (uint32_t t : lists[size_t(b)]) {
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
  int seen = 0, count = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (!depth_.contains(x + dx, y + dy)) continue;
      ++count;
      seen += h >= depth_.at(x + dx, y + dy);
    }
  return count ? double(seen) / count : 1.0;
}

}  // namespace tsun
