#include "tsun/picture/contour.h"

#include <algorithm>
#include <cmath>

namespace tsun {
namespace {

// The Cardinal segment from p1 to p2 with neighbours p0 and p3 (thesis 5.1.1).
V2d cardinal(const V2d& p0, const V2d& p1, const V2d& p2, const V2d& p3, double u, double t) {
  const double s = (1 - t) * 0.5;
  const V2d m1 = (p2 - p0) * s, m2 = (p3 - p1) * s;
  const double u2 = u * u, u3 = u2 * u;
  return p1 * (2 * u3 - 3 * u2 + 1) + m1 * (u3 - 2 * u2 + u) + p2 * (-2 * u3 + 3 * u2) +
         m2 * (u3 - u2);
}

double cross(const V2d& a, const V2d& b) {
  return a.x * b.y - a.y * b.x;
}

// Whether segments p-q and r-s cross; if so, the shares along each.
bool segments_cross(const V2d& p, const V2d& q, const V2d& r, const V2d& s, double& t, double& u) {
  const V2d d1 = q - p, d2 = s - r;
  const double den = cross(d1, d2);
  if (std::abs(den) < 1e-12) return false;
  t = cross(r - p, d2) / den;
  u = cross(r - p, d1) / den;
  return t >= 0 && t < 1 && u >= 0 && u < 1;
}

}  // namespace

Contour::Contour(std::vector<V2d> control, double tension)
    : control_(std::move(control)), tension_(tension) {
  const size_t n = control_.size();
  for (size_t i = 0; i < n; ++i) {
    const V2d& p0 = control_[(i + n - 1) % n];
    const V2d& p1 = control_[i];
    const V2d& p2 = control_[(i + 1) % n];
    const V2d& p3 = control_[(i + 2) % n];
    for (int k = 0; k < kSamplesPerSpan; ++k)
      polygon_.push_back(cardinal(p0, p1, p2, p3, double(k) / kSamplesPerSpan, tension_));
  }
  arc_.assign(polygon_.size() + 1, 0);
  for (size_t i = 0; i < polygon_.size(); ++i)
    arc_[i + 1] = arc_[i] + (polygon_[(i + 1) % polygon_.size()] - polygon_[i]).length();
}

bool Contour::contains(const V2d& p) const {
  bool inside = false;
  const size_t n = polygon_.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const V2d& a = polygon_[i];
    const V2d& b = polygon_[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

V2d Contour::at(double arc) const {
  const double total = length();
  arc = std::fmod(arc, total);
  if (arc < 0) arc += total;
  const size_t i = size_t(std::upper_bound(arc_.begin(), arc_.end(), arc) - arc_.begin()) - 1;
  const size_t k = std::min(i, polygon_.size() - 1);
  const double span = arc_[k + 1] - arc_[k];
  const double f = span > 0 ? (arc - arc_[k]) / span : 0;
  return polygon_[k] * (1 - f) + polygon_[(k + 1) % polygon_.size()] * f;
}

std::vector<std::pair<double, double>> Contour::crossings(const V2d& a, const V2d& b) const {
  std::vector<std::pair<double, double>> out;
  const size_t n = polygon_.size();
  for (size_t i = 0; i < n; ++i) {
    const V2d& r = polygon_[i];
    const V2d& s = polygon_[(i + 1) % n];
    double t, u;
    if (segments_cross(a, b, r, s, t, u)) out.push_back({t, arc_[i] + u * (arc_[i + 1] - arc_[i])});
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::pair<size_t, size_t>> Contour::self_crossing() const {
  const size_t n = polygon_.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the closing edge meets the first at a vertex
      double t, u;
      if (segments_cross(polygon_[i], polygon_[(i + 1) % n], polygon_[j], polygon_[(j + 1) % n], t,
                         u))
        return std::pair{i, j};
    }
  return std::nullopt;
}

}  // namespace tsun
