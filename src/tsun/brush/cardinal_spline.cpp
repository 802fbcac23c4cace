#include "tsun/brush/cardinal_spline.h"

#include <algorithm>
#include <cmath>

namespace tsun {

V2f cardinal_point(const std::vector<V2f>& p, size_t i, float u, float tension) {
  const size_t n = p.size();
  const V2f& p1 = p[i];
  const V2f& p2 = p[std::min(i + 1, n - 1)];
  const V2f& p0 = i == 0 ? p1 : p[i - 1];
  const V2f& p3 = i + 2 < n ? p[i + 2] : p2;
  const float s = (1 - tension) * 0.5f;
  V2f m1 = (p2 - p0) * s, m2 = (p3 - p1) * s;
  float u2 = u * u, u3 = u2 * u;
  return p1 * (2 * u3 - 3 * u2 + 1) + m1 * (u3 - 2 * u2 + u) + p2 * (-2 * u3 + 3 * u2) +
         m2 * (u3 - u2);
}

std::vector<SplineSample> sample_cardinal(const std::vector<V2f>& p, float tension,
                                          float max_step) {
  std::vector<SplineSample> out;
  if (p.empty()) return out;
  out.push_back({p[0], 0});
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    // The chord length bounds the curve's length well for these gentle segments; doubling the
    // count guards the overshoot of a tight turn.
    float chord = (p[i + 1] - p[i]).length();
    int n = std::max(1, int(std::ceil(2 * chord / max_step)));
    for (int k = 1; k <= n; ++k) {
      float u = float(k) / n;
      out.push_back({cardinal_point(p, i, u, tension), float(i) + u});
    }
  }
  return out;
}

}  // namespace tsun
