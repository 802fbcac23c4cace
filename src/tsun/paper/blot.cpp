#include "tsun/paper/blot.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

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

  // The outside: papels below the threshold reached from the sheet's border (4-connected).
  // Whatever else is below it is a hole in the blot.
  const int W = g.width(), H = g.height();
  std::vector<uint8_t> outside(size_t(W) * H, 0);
  std::vector<int> stack;
  auto reach = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= W || y >= H || in(x, y)) return;
    uint8_t& o = outside[size_t(y) * W + x];
    if (!o) o = 1, stack.push_back(y * W + x);
  };
  for (int x = 0; x < W; ++x) reach(x, 0), reach(x, H - 1);
  for (int y = 0; y < H; ++y) reach(0, y), reach(W - 1, y);
  while (!stack.empty()) {
    const int p = stack.back();
    stack.pop_back();
    const int x = p % W, y = p / W;
    reach(x + 1, y), reach(x - 1, y), reach(x, y + 1), reach(x, y - 1);
  }
  auto filled = [&](int x, int y) { return g.contains(x, y) && !outside[size_t(y) * W + x]; };
  double area = 0, perimeter = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (!filled(x, y)) continue;
      area += 1;
      perimeter += !filled(x + 1, y) + !filled(x - 1, y) + !filled(x, y + 1) + !filled(x, y - 1);
    }
  b.holes = area - b.area;
  b.outline = perimeter;
  b.outline_roughness = perimeter / (8 * std::sqrt(area / std::numbers::pi));
  return b;
}

}  // namespace tsun
