#include "tsun/paper/blot.h"

#include <cmath>
#include <numbers>

namespace tsun {

Blot measure_blot(const Grid<float>& g, float threshold) {
  Blot b;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  auto in = [&](int x, int y) { return g.contains(x, y) && g.at(x, y) >= threshold; };
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (!in(x, y)) continue;
      b.area += 1, b.total += g.at(x, y);
      sx += x, sy += y, sxx += double(x) * x, syy += double(y) * y, sxy += double(x) * y;
      b.perimeter += !in(x + 1, y) + !in(x - 1, y) + !in(x, y + 1) + !in(x, y - 1);
    }
  if (b.area == 0) return b;
  b.radius = std::sqrt(b.area / std::numbers::pi);
  const double mx = sx / b.area, my = sy / b.area;
  const double cxx = sxx / b.area - mx * mx, cyy = syy / b.area - my * my;
  const double cxy = sxy / b.area - mx * my;
  const double mean = (cxx + cyy) / 2, d = std::sqrt((cxx - cyy) * (cxx - cyy) / 4 + cxy * cxy);
  b.aspect = mean - d > 0 ? std::sqrt((mean + d) / (mean - d)) : 1;
  // A digital circle's 4-connected boundary is 8r long (its edges run along the grid), so a
  // smooth round blot has roughness 1.
  b.roughness = b.perimeter / (8 * b.radius);
  return b;
}

}  // namespace tsun
