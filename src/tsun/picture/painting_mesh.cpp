#include "tsun/picture/painting_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace tsun {
namespace {

double cross(const V2d& a, const V2d& b) {
  return a.x * b.y - a.y * b.x;
}

// Step 1 for one corner: where the diagonal through `from` and `other` crosses the contour on
// `from`'s side (the crossing nearest `from` along the line), as an arc along the contour.
std::optional<double> corner_arc(const Contour& c, const V2d& from, const V2d& other) {
  const V2d d = from - other;
  if (d.length() < 1e-9) return std::nullopt;
  const double reach = 4 * (c.length() + d.length());
  const V2d dir = d.normalized();
  const V2d a = other - dir * reach, b = from + dir * reach;  // the whole line, in practice
  double best = INFINITY, arc = 0;
  for (const auto& [t, s] : c.crossings(a, b)) {
    const double along = (a + (b - a) * t - from).length();
    if (along < best) best = along, arc = s;
  }
  if (!std::isfinite(best)) return std::nullopt;
  return arc;
}

// The arc from `a` forward to `b` around a path of length `total`.
double forward(double a, double b, double total) {
  double d = std::fmod(b - a, total);
  return d < 0 ? d + total : d;
}

}  // namespace

std::optional<PaintingMesh> PaintingMesh::make(const Contour& c, const Corners& user,
                                               std::string& why) {
  const auto lu = corner_arc(c, user.lu, user.rd), rd = corner_arc(c, user.rd, user.lu);
  const auto ru = corner_arc(c, user.ru, user.ld), ld = corner_arc(c, user.ld, user.ru);
  if (!lu || !rd) {
    why = "the diagonal from corner lu to rd does not cross the contour";
    return std::nullopt;
  }
  if (!ru || !ld) {
    why = "the diagonal from corner ru to ld does not cross the contour";
    return std::nullopt;
  }
  // Round the contour from LU the corners come RU, RD, LD (or the reverse way round).
  const double total = c.length();
  const double to_ru = forward(*lu, *ru, total), to_rd = forward(*lu, *rd, total),
               to_ld = forward(*lu, *ld, total);
  int sense = 0;
  if (to_ru < to_rd && to_rd < to_ld) sense = 1;
  if (to_ld < to_rd && to_rd < to_ru) sense = -1;
  if (sense == 0 || to_ru == 0 || to_ld == 0) {
    why = "the corners are not in order around the contour (lu, ru, rd, ld one way round)";
    return std::nullopt;
  }
  // Step 2: nine vertices between each pair of neighbouring corners, evenly along the contour,
  // each side going the way round that passes no other corner.
  const std::array<double, 4> all{*lu, *ru, *rd, *ld};
  auto side = [&](double from, double to) {
    double span = forward(from, to, total);
    for (double other : all)
      if (other != from && other != to && forward(from, other, total) < span) {
        span = -forward(to, from, total);
        break;
      }
    std::array<V2d, kSide> s;
    for (int i = 0; i < kSide; ++i) s[size_t(i)] = c.at(from + span * i / kCells);
    return s;
  };
  const auto top = side(*lu, *ru), bottom = side(*ld, *rd);
  const auto left = side(*lu, *ld), right = side(*ru, *rd);
  // Step 3: the interior. Built from the left side (each row the left vertex plus the top and
  // bottom sides' shape measured from their left ends, Fig 6.4b) and from the right side
  // (Fig 6.4c), blended linearly across (Fig 6.4d); this reproduces all four sides exactly.
  PaintingMesh m;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const double u = double(i) / kCells, v = double(j) / kCells;
      const V2d shape_left = (top[i] - top[0]) * (1 - v) + (bottom[i] - bottom[0]) * v;
      const V2d shape_right = (top[i] - top[kCells]) * (1 - v) + (bottom[i] - bottom[kCells]) * v;
      const V2d from_left = left[size_t(j)] + shape_left;
      const V2d from_right = right[size_t(j)] + shape_right;
      m.vertex_[size_t(j) * kSide + i] = from_left * (1 - u) + from_right * u;
    }
  m.choose_diagonals();
  return m;
}

void PaintingMesh::choose_diagonals() {
  double total = 0;
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i)
      total += cross(vertex(i + 1, j) - vertex(i, j), vertex(i, j + 1) - vertex(i, j));
  const double sense = total >= 0 ? 1 : -1;
  auto turns = [&](const V2d& p, const V2d& q, const V2d& r) {
    return sense * cross(q - p, r - p) > 0;
  };
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const V2d &a = vertex(i, j), &b = vertex(i + 1, j), &cc = vertex(i + 1, j + 1),
                &d = vertex(i, j + 1);
      uint8_t& split = split_[size_t(j) * kCells + i];
      split = turns(a, b, cc) && turns(a, cc, d) ? 0 : turns(a, b, d) && turns(b, cc, d) ? 1 : 2;
    }
}

V2d PaintingMesh::at(double u, double v) const {
  u = std::clamp(u, 0.0, 1.0) * kCells, v = std::clamp(v, 0.0, 1.0) * kCells;
  const int i = std::min(int(u), kCells - 1), j = std::min(int(v), kCells - 1);
  const double fu = u - i, fv = v - j;
  const V2d &a = vertex(i, j), &b = vertex(i + 1, j), &cc = vertex(i + 1, j + 1),
            &d = vertex(i, j + 1);
  if (split_[size_t(j) * kCells + i] == 1) {  // triangles (a, b, d) and (c, d, b)
    if (fu + fv <= 1) return a + (b - a) * fu + (d - a) * fv;
    return cc + (d - cc) * (1 - fu) + (b - cc) * (1 - fv);
  }
  // Triangles (a, b, c) and (a, c, d), split along fu = fv.
  if (fu >= fv) return a + (b - a) * (fu - fv) + (cc - a) * fv;
  return a + (cc - a) * fu + (d - a) * (fv - fu);
}

std::optional<V2d> PaintingMesh::uv_of(const V2d& p) const {
  // p = o + e1 x + e2 y with x, y >= 0 and x + y <= 1 in triangle (o, o + e1, o + e2).
  auto solve = [&](const V2d& o, const V2d& e1, const V2d& e2, double& x, double& y) {
    const double den = cross(e1, e2);
    if (std::abs(den) < 1e-12) return false;
    x = cross(p - o, e2) / den, y = cross(e1, p - o) / den;
    const double eps = 1e-9;
    return x >= -eps && y >= -eps && x + y <= 1 + eps;
  };
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const V2d &a = vertex(i, j), &b = vertex(i + 1, j), &cc = vertex(i + 1, j + 1),
                &d = vertex(i, j + 1);
      double x, y;
      if (split_[size_t(j) * kCells + i] == 1) {
        if (solve(a, b - a, d - a, x, y)) return V2d((i + x) / kCells, (j + y) / kCells);
        if (solve(cc, d - cc, b - cc, x, y)) return V2d((i + 1 - x) / kCells, (j + 1 - y) / kCells);
        continue;
      }
      if (solve(a, b - a, cc - a, x, y)) return V2d((i + x + y) / kCells, (j + y) / kCells);
      if (solve(a, cc - a, d - a, x, y)) return V2d((i + x) / kCells, (j + x + y) / kCells);
    }
  return std::nullopt;
}

std::optional<std::pair<int, int>> PaintingMesh::folded_cell() const {
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i)
      if (split_[size_t(j) * kCells + i] == 2) return std::pair{i, j};
  return std::nullopt;
}

Corners PaintingMesh::corners() const {
  return {vertex(0, 0), vertex(0, kCells), vertex(kCells, 0), vertex(kCells, kCells)};
}

}  // namespace tsun
