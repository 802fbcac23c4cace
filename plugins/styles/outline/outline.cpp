// outline: the silhouette and border lines of the terrain (thesis 7.2, Fig 7.4d), thick near
// the camera and thin far away, tapered at both ends. Its parameters are declared once, in
// tsun_style_outline() below; `tsun styles outline` prints them.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/streamline_strokes.h"
#include "tsun/view/outline_paths.h"

namespace tsun {
namespace {

// What lies just beside a line's point, across it: sky (the skyline), a farther form that this
// one overlaps, or the same rock on both sides (a fold inside a form).
enum class Beside { Sky, Overlap, Fold };

Beside beside(const ViewBuffers& v, const OutlinePath& path, size_t i, float reach,
              double overlap_jump) {
  const size_t j = std::min(i + 1, path.points.size() - 1), k = i > 0 ? i - 1 : 0;
  V2f along = path.points[j] - path.points[k];
  if (along.length() <= 0) return Beside::Fold;
  along.normalize();
  const V2f across(-along.y, along.x);
  float behind = 0;
  for (float side : {-1.0f, 1.0f}) {
    const V2f q = path.points[i] + across * (side * reach);
    const int x = int(std::floor(q.x)), y = int(std::floor(q.y));
    if (!v.depth.contains(x, y)) continue;
    const float d = v.depth.at(x, y);
    if (!std::isfinite(d)) return Beside::Sky;
    behind = std::max(behind, d);
  }
  return behind > path.depth[i] * (1 + overlap_jump) ? Beside::Overlap : Beside::Fold;
}

class OutlineStyle : public Style {
 public:
  explicit OutlineStyle(const ParamSet& p)
      : width_(p.real("width")),
        far_width_(p.real("far_width")),
        min_length_(p.real("min_length")),
        taper_(p.real("taper")),
        ink_(p.real("ink")),
        pressure_(p.real("pressure")),
        tension_(p.real("tension")),
        spacing_(p.real("point_spacing")),
        far_fade_(p.real("far_fade")),
        far_min_length_(p.real("far_min_length")),
        merge_distance_(p.real("merge_distance")),
        merge_share_(p.real("merge_share")),
        overlap_jump_(p.real("overlap_jump")),
        overlap_width_(p.real("overlap_width")),
        fold_ink_(p.real("fold_ink")),
        far_folds_(p.real("far_folds")),
        crease_ink_(p.real("crease_ink")),
        crease_width_(p.real("crease_width")) {
    options_.borders = p.boolean("borders");
    options_.visibility_tolerance = p.real("visibility_tolerance");
    options_.crease_angle = p.real("crease_angle");
  }

  std::vector<Stroke> strokes(const FrameView& f) const override {
    std::vector<OutlinePath> paths =
        find_outline_paths(f.terrain.mesh, f.terrain.edges, f.camera, f.view, options_);
    // Widths are given for a 1080-line frame, so a half-size preview looks the same.
    const double scale = width_scale(f);
    const DepthRange depths = depth_range(f.terrain);

    // The outline's own level of detail: far lines must be longer to be drawn, and a line that
    // mostly runs where a weightier one (longer, nearer) already is is dropped, so a far range
    // is one silhouette, not a tangle of short overlapping pieces.
    struct Candidate {
      const OutlinePath* path;
      double length, fog, weight;
    };
    std::vector<Candidate> candidates;
    for (const OutlinePath& path : paths) {
      if (path.points.size() < 2) continue;
      std::vector<float> d = path.depth;
      std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
      const double fog = fog_at(f, d[d.size() / 2]);
      const double length = path.length();
      if (length < (min_length_ + far_min_length_ * fog) * scale) continue;
      // "Distant mountains have no wrinkles": in the mist a range is its silhouette alone, so
      // lines with the same rock on both sides for most of their length go.
      if (fog > far_folds_) {
        size_t folds = 0;
        for (size_t i = 0; i < path.points.size(); ++i)
          folds += beside(f.view, path, i, float(4 * scale), overlap_jump_) == Beside::Fold;
        if (2 * folds > path.points.size()) continue;
      }
      candidates.push_back({&path, length, fog, length * (1 - fog) * (1 - fog)});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
      return a.weight != b.weight ? a.weight > b.weight : a.path->id < b.path->id;
    });
    const double cell = std::max(1.0, merge_distance_ * scale);
    const int GW = int(f.camera.width() / cell) + 1, GH = int(f.camera.height() / cell) + 1;
    Grid<uint8_t> taken(GW, GH, 0);
    auto cell_of = [&](V2f p) {
      return std::pair<int, int>{std::clamp(int(p.x / cell), 0, GW - 1),
                                 std::clamp(int(p.y / cell), 0, GH - 1)};
    };
    std::vector<Stroke> out;
    for (const Candidate& c : candidates) {
      const OutlinePath& path = *c.path;
      // The cells the line runs through, about two samples a cell.
      std::vector<std::pair<int, int>> cells;
      for (size_t i = 0; i + 1 < path.points.size(); ++i) {
        const V2f a = path.points[i], b = path.points[i + 1];
        const int n = 1 + int((b - a).length() / (0.5 * cell));
        for (int k = 0; k < n; ++k) cells.push_back(cell_of(a + (b - a) * (float(k) / n)));
      }
      cells.push_back(cell_of(path.points.back()));
      // Far lines merge from farther away: the mist blurs what lies between them.
      const int reach = 1 + int(std::lround(2 * c.fog));
      size_t covered = 0;
      for (auto [x, y] : cells) {
        bool near = false;
        for (int dy = -reach; dy <= reach && !near; ++dy)
          for (int dx = -reach; dx <= reach && !near; ++dx)
            near = taken.contains(x + dx, y + dy) && taken.at(x + dx, y + dy);
        covered += near;
      }
      if (double(covered) > merge_share_ * double(cells.size())) continue;
      for (auto [x, y] : cells) taken.at(x, y) = 1;
      if (Stroke s = line_stroke(f, path, c.length, scale, depths); s.points.size() >= 2)
        out.push_back(std::move(s));
    }
    return out;
  }

 private:
  Stroke line_stroke(const FrameView& f, const OutlinePath& path, double length, double scale,
                     const DepthRange& depths) const {
    Stroke s;
    s.id = path.id;
    s.layer = f.layer;
    s.tension = float(tension_);
    s.technique = Technique::Vertical;  // outlines are drawn with the brush upright (5.2)
    s.brush = f.brush;
    const ViewBuffers& v = f.view;
    // Thin the control points to about point_spacing pixels apart; keep both ends.
    double along = 0, since = 1e30;
    for (size_t i = 0; i < path.points.size(); ++i) {
      if (i > 0) {
        double step = (path.points[i] - path.points[i - 1]).length();
        along += step;
        since += step;
      }
      bool last = i + 1 == path.points.size();
      if (since < spacing_ * scale && !last) continue;
      since = 0;
      double width = depth_width(depths, path.depth[i], width_ * scale, far_width_);
      // Where this form overlaps a farther one the line is the weightiest; against the sky it
      // is the skyline; a fold inside a form, with the same rock on both sides, is lighter.
      float ink = float(ink_);
      const Beside side = beside(v, path, i, float(width / 2 + 3 * scale), overlap_jump_);
      if (side == Beside::Overlap) width *= overlap_width_;
      if (side == Beside::Fold) ink *= float(fold_ink_);
      if (path.crease) ink *= float(crease_ink_), width *= crease_width_;
      // Atmospheric perspective: the line pales with the mist at its distance.
      // The near plane keeps its black (fog^1.5 is small there); squared, as the eye reads a
      // thin line's darkness as its ink times its width, and both fall.
      const double fog = fog_at(f, path.depth[i]);
      const double pale = 1 - far_fade_ * fog * std::sqrt(fog);
      ink *= float(pale * pale);
      // Taper: the brush lands and lifts over `taper` of the length at each end, its pressure
      // rising from a light touch, which narrows the line (eq. 5.6).
      double end = std::min(along, length - along) / std::max(1e-9, taper_ * length);
      double lift = taper_ > 0 ? std::sqrt(std::clamp(end, 0.0, 1.0)) : 1.0;
      double pressure = kLanding + (pressure_ - kLanding) * lift;
      float b = float(width / 2);
      s.points.push_back({path.points[i], b * 0.6f, b, float(pressure), ink});
    }
    return s;
  }

  static constexpr double kLanding = 0.12;  // pressure where a line starts and ends
  double width_, far_width_, min_length_, taper_, ink_, pressure_, tension_, spacing_;
  double far_fade_, far_min_length_, merge_distance_, merge_share_, overlap_jump_, overlap_width_,
      fold_ink_, far_folds_, crease_ink_, crease_width_;
  OutlineOptions options_;
};

}  // namespace

StyleInfo tsun_style_outline() {
  return {
      "outline",
      "outline",
      "silhouette and border lines of the terrain (thesis 7.2)",
      {
          ParamDecl::real("width", 4, 0, 100,
                          "stroke width in pixels at 1080 lines, nearest to the camera"),
          ParamDecl::real("far_width", 0.45, 0, 1,
                          "width at the farthest terrain, as a fraction of width"),
          ParamDecl::real("min_length", 6, 0, 1e6,
                          "lines shorter than this many pixels (at 1080 lines) are not drawn"),
          ParamDecl::real("taper", 0.15, 0, 0.5,
                          "fraction of a line's length over which each end thins"),
          ParamDecl::real("ink", 1, 0, 1, "ink density the brush lays"),
          ParamDecl::real("pressure", 1, 0.12, 1,
                          "brush pressure along a line (eq. 5.6): the line is pressure x width"),
          ParamDecl::real("tension", 0.2, -1, 1,
                          "Cardinal spline tension (0.2 hard rock, -0.5 soft rock)"),
          ParamDecl::real("point_spacing", 3, 0.5, 100,
                          "pixels between control points of the spline"),
          ParamDecl::real("visibility_tolerance", 0.01, 0, 1,
                          "relative depth slack when testing a line against the depth buffer"),
          ParamDecl::boolean("borders", true,
                             "draw the terrain's border edges as well as its silhouettes"),
          ParamDecl::real("far_fade", 0.95, 0, 1,
                          "how much of its ink a line loses where the mist takes all the tone"),
          ParamDecl::real("far_min_length", 80, 0, 1e6,
                          "pixels (at 1080 lines) a line must add to min_length, times the "
                          "mist's share of the tone, to be drawn: far lines are long or none"),
          ParamDecl::real("merge_distance", 4, 0, 100,
                          "pixels (at 1080 lines): a line running this close to a weightier one "
                          "for most of its length is dropped"),
          ParamDecl::real("merge_share", 0.5, 0, 1,
                          "share of a line's length that may run by a weightier one"),
          ParamDecl::real("overlap_jump", 0.15, 0, 100,
                          "relative depth jump beside a line that makes it the outline of a "
                          "form overlapping a farther one"),
          ParamDecl::real("overlap_width", 1.5, 1, 10,
                          "width of a line where a form overlaps a farther one, as a multiple"),
          ParamDecl::real("fold_ink", 0.8, 0, 1,
                          "ink of a line with the same rock on both sides, as a fraction"),
          ParamDecl::real("far_folds", 0.4, 0, 1,
                          "where the mist takes more than this share of the tone, only lines "
                          "against the sky or a farther form are drawn, not folds"),
          ParamDecl::real("crease_angle", 5, 0, 180,
                          "sharp ridges facing the camera, their faces' normals more than this "
                          "many degrees apart, are lines too (the bones inside a form; 0: none)"),
          ParamDecl::real("crease_ink", 0.8, 0, 1, "ink of a ridge line, as a fraction"),
          ParamDecl::real("crease_width", 0.7, 0.1, 1, "width of a ridge line, as a fraction"),
      },
      [](const ParamSet& p) { return std::make_unique<OutlineStyle>(p); },
  };
}

}  // namespace tsun
