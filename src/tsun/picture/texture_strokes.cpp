#include "tsun/picture/texture_strokes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tsun/core/random.h"

namespace tsun {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

float lightness_at(const Grid<float>& l, const V2d& p) {
  const int x = std::clamp(int(std::floor(p.x)), 0, l.width() - 1);
  const int y = std::clamp(int(std::floor(p.y)), 0, l.height() - 1);
  return l.at(x, y);
}

}  // namespace

std::vector<ParamDecl> texture_param_decls_2d(PictureStyle style) {
  const bool hemp = style == PictureStyle::HempFiber;
  return {
      ParamDecl::real("exclusive_radius", hemp ? 9 : 14, 0.5, 1000,
                      "a knot's exclusive radius where the picture is black, pixels"),
      ParamDecl::real("exclusive_radius_lit", hemp ? 40 : 50, 0.5, 1000,
                      "... and where it is white (knots are sparser where it is light)"),
      ParamDecl::real("length", hemp ? 5 : 2, 1, 10,
                      "average stroke length, in rows of the painting mesh (6.3)"),
      ParamDecl::real("alpha", hemp ? 75 : 60, 0, 180,
                      "degrees from the mesh's x axis to the primary stroke (6.4)"),
      ParamDecl::real("beta", hemp ? 30 : 20, 0, 180,
                      "degrees from the primary stroke to the secondary at a crossing (6.4)"),
      ParamDecl::real("crossing", hemp ? 0.5 : 0.3, 0, 1,
                      "share of the knots that make two crossing strokes"),
      ParamDecl::real("perturb", hemp ? 2 : 1.5, 0, 100,
                      "control points move up to this many pixels (6.5)"),
      ParamDecl::real("size", hemp ? 1.8 : 5, 0.2, 100,
                      "brush size: the contact ellipse's semi-axis B, pixels"),
      ParamDecl::real("pressure", hemp ? 0.6 : 0.8, 0.05, 1,
                      "pressure at the turning points (vertical brush; Table 6.1: 0.4)"),
      ParamDecl::real("tension", 0.2, -1, 1, "Cardinal spline tension t (Table 6.1: 0.2)"),
      ParamDecl::real("ink", 0.9, 0, 1, "ink tone where the picture is black"),
      ParamDecl::real("light_ink", 0.3, 0, 1, "ink tone where it is white, as a fraction of ink"),
  };
}

TextureParams2d texture_params_2d_from(const ParamSet& p) {
  TextureParams2d t;
  t.exclusive_radius = p.real("exclusive_radius");
  t.exclusive_radius_lit = p.real("exclusive_radius_lit");
  t.length = p.real("length"), t.alpha = p.real("alpha"), t.beta = p.real("beta");
  t.crossing = p.real("crossing"), t.perturb = p.real("perturb"), t.size = p.real("size");
  t.pressure = p.real("pressure"), t.tension = p.real("tension");
  t.ink = p.real("ink"), t.light_ink = p.real("light_ink");
  return t;
}

std::vector<Knot> place_knots(const Contour& contour, const PaintingMesh& mesh,
                              const Grid<float>& lightness, const TextureParams2d& p,
                              uint64_t seed) {
  V2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const V2d& q : contour.polygon())
    lo = V2d(std::min(lo.x, q.x), std::min(lo.y, q.y)),
    hi = V2d(std::max(hi.x, q.x), std::max(hi.y, q.y));
  const double r_dark = std::min(p.exclusive_radius, p.exclusive_radius_lit);
  const double r_max = std::max(p.exclusive_radius, p.exclusive_radius_lit);
  const V2d extent = hi - lo;
  // Enough darts to fill the box at the dark radius several times over.
  const double darts =
      std::min(4e6, 40 * extent.x * extent.y / (std::numbers::pi * r_dark * r_dark));
  // A grid of cells r_dark wide holding the knots, to find the neighbours of a dart.
  const int gw = std::max(1, int(std::ceil(extent.x / r_dark))),
            gh = std::max(1, int(std::ceil(extent.y / r_dark)));
  std::vector<std::vector<uint32_t>> cells(size_t(gw) * gh);
  const int reach = int(std::ceil(r_max / r_dark));
  std::vector<Knot> knots;
  std::vector<double> radius;
  for (uint64_t i = 0; i < uint64_t(darts); ++i) {
    const V2d q =
        lo + V2d(extent.x * random_uniform({seed, i, 0}), extent.y * random_uniform({seed, i, 1}));
    if (!contour.contains(q)) continue;
    const double l = lightness_at(lightness, q);
    const double r = p.exclusive_radius + (p.exclusive_radius_lit - p.exclusive_radius) * l;
    const int cx = std::min(gw - 1, int((q.x - lo.x) / r_dark)),
              cy = std::min(gh - 1, int((q.y - lo.y) / r_dark));
    bool free = true;
    for (int y = std::max(0, cy - reach); y <= std::min(gh - 1, cy + reach) && free; ++y)
      for (int x = std::max(0, cx - reach); x <= std::min(gw - 1, cx + reach) && free; ++x)
        for (uint32_t k : cells[size_t(y) * gw + x])
          if ((knots[k].position - q).length() < std::max(r, radius[k])) {
            free = false;
            break;
          }
    if (!free) continue;
    const std::optional<V2d> uv = mesh.uv_of(q);
    if (!uv) continue;
    cells[size_t(cy) * gw + cx].push_back(uint32_t(knots.size()));
    knots.push_back({q, *uv});
    radius.push_back(r);
  }
  return knots;
}

std::vector<TextureStroke> knot_strokes(const Contour& contour, const PaintingMesh& mesh,
                                        const std::vector<Knot>& knots,
                                        const Grid<float>& lightness, const TextureParams2d& p,
                                        PictureStyle style, const BrushParams& brush, int layer,
                                        uint64_t seed, uint64_t id_base) {
  constexpr int n = PaintingMesh::kCells;
  std::vector<TextureStroke> out;
  for (size_t k = 0; k < knots.size(); ++k) {
    const Knot& knot = knots[k];
    const uint64_t key = id_base + 2 * k;
    auto u = [&](uint64_t which, uint64_t i) { return random_uniform({seed, key, which, i}); };
    // The mesh's axes at the knot, in pixels per unit of u and v.
    const double h = 1e-3;
    const double u0 = std::clamp(knot.uv.x, h, 1 - h), v0 = std::clamp(knot.uv.y, h, 1 - h);
    const V2d e_u = (mesh.at(u0 + h, v0) - mesh.at(u0 - h, v0)) / (2 * h);
    const V2d e_v = (mesh.at(u0, v0 + h) - mesh.at(u0, v0 - h)) / (2 * h);
    const double det = e_u.x * e_v.y - e_u.y * e_v.x;
    if (std::abs(det) < 1e-9 || e_u.length() < 1e-9) continue;
    // Angles are measured in the picture from the mesh's x axis, turning up the mesh.
    const V2d x_axis = e_u.normalized();
    V2d up(x_axis.y, -x_axis.x);
    if (up.dot(e_v) > 0) up = -up;
    const bool pair = u(0, 0) < p.crossing;
    for (int which = 0; which < (pair ? 2 : 1); ++which) {
      const double angle = (p.alpha + (which ? p.beta : 0)) * kDegree;
      const V2d t = x_axis * std::cos(angle) + up * std::sin(angle);
      // The same direction in the mesh: solve e_u du + e_v dv = t.
      const double du = (t.x * e_v.y - t.y * e_v.x) / det, dv = (e_u.x * t.y - e_u.y * t.x) / det;
      const double slope = std::clamp(du / (std::abs(dv) < 1e-6 ? (dv < 0 ? -1e-6 : 1e-6) : dv),
                                      -3.0, 3.0);  // cells across per row down
      // Rows (6.3): about `length`, never the same for every stroke, and always the knot's row.
      const int rows = std::clamp(int(std::lround(p.length + 2 * (u(1 + which, 0) - 0.5))), 1, n);
      const int row0 = std::min(n - 1, int(v0 * n));
      const int first_lo = std::max(0, row0 - rows + 1), first_hi = std::min(row0, n - rows);
      const int first = first_lo + std::min(first_hi - first_lo,
                                            int(u(1 + which, 1) * (first_hi - first_lo + 1)));
      // Control points: the stroke's ends on its first and last rows' edges, one in each row
      // between (the knot itself in its own row), in the mesh and then in the picture.
      std::vector<double> vs{double(first) / n};
      for (int j = first; j < first + rows; ++j) vs.push_back(j == row0 ? v0 : (j + 0.5) / n);
      vs.push_back(double(first + rows) / n);
      std::vector<V2d> pts;
      size_t knot_at = 0;
      for (size_t i = 0; i < vs.size(); ++i) {
        const double uu = u0 + (vs[i] - v0) * slope;
        if (uu < 0 || uu > 1) {
          if (vs[i] < v0) continue;  // before the knot: start later
          break;                     // after: end here
        }
        V2d q = mesh.at(uu, vs[i]);
        if (vs[i] == v0) {
          q = knot.position, knot_at = pts.size();
        } else {  // 6.5: perturbed within the range
          q +=
              V2d((u(3 + which, i) - 0.5) * 2 * p.perturb, (u(5 + which, i) - 0.5) * 2 * p.perturb);
        }
        pts.push_back(q);
      }
      // Inside the contour only: from the knot out, up to the first point outside.
      size_t a = knot_at, b = knot_at;
      while (a > 0 && contour.contains(pts[a - 1])) --a;
      while (b + 1 < pts.size() && contour.contains(pts[b + 1])) ++b;
      if (b == a) continue;
      TextureStroke ts;
      ts.knot = k, ts.secondary = which == 1, ts.rows = rows;
      Stroke& s = ts.stroke;
      s.id = key + uint64_t(which);
      s.layer = layer;
      s.technique = style == PictureStyle::HempFiber ? Technique::Vertical : Technique::Slanted;
      s.tension = float(p.tension);
      s.brush = brush;
      for (size_t i = a; i <= b; ++i) {
        const float ink = tone(float(p.ink), lightness_at(lightness, pts[i]), float(p.light_ink));
        s.points.push_back({V2f(float(pts[i].x), float(pts[i].y)), float(0.6 * p.size),
                            float(p.size), float(p.pressure), ink});
      }
      out.push_back(std::move(ts));
    }
  }
  return out;
}

}  // namespace tsun
