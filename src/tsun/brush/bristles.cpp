#include "tsun/brush/bristles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tsun {

std::vector<BristleSite> bristle_sites(float base_angle, int per_radius) {
  std::vector<BristleSite> sites;
  const int radii = std::max(1, int(std::floor(360.0f / base_angle + 1e-4f)));
  for (int i = 0; i < radii; ++i) {
    double theta = i * double(base_angle) * std::numbers::pi / 180;
    for (int j = 1; j <= per_radius; ++j) {
      double d = double(j) / per_radius;
      sites.push_back({float(d * std::cos(theta)), float(d * std::sin(theta))});
    }
  }
  return sites;
}

float slanted_pressure(const BrushParams& b, float u) {
  if (u <= 0 || u >= 1) return 0;
  const float v = 1 - u, base = u * v;
  const float p1 = base * (b.a1 * v * v + b.b1 * v + b.c1);
  const float p2 = base;
  const float p3 = base * (b.a3 * u * u + b.b3 * u + b.c3);
  return std::clamp(b.k1 * p1 + b.k2 * p2 + b.k3 * p3, 0.0f, 1.0f);
}

}  // namespace tsun
