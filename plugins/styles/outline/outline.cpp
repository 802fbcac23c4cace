// outline: the silhouette and border lines of the terrain (thesis 7.2, Fig 7.4d), thick near
// the camera and thin far away, tapered at both ends. Its parameters are declared once, in
// tsun_style_outline() below; `tsun styles outline` prints them.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/view/outline_paths.h"

namespace tsun {
namespace {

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
        spacing_(p.real("point_spacing")) {
    options_.borders = p.boolean("borders");
    options_.visibility_tolerance = p.real("visibility_tolerance");
  }

  std::vector<Stroke> strokes(const FrameView& f) const override {
    std::vector<OutlinePath> paths =
        find_outline_paths(f.terrain.mesh, f.terrain.edges, f.camera, f.view, options_);
    // Widths are given for a 1080-line frame, so a half-size preview looks the same.
    const double scale = f.camera.height() / 1080.0;
    float near_depth = INFINITY, far_depth = 0;
    for (size_t i = 0; i < f.view.depth.size(); ++i) {
      float d = f.view.depth.data()[i];
      if (std::isfinite(d))
        near_depth = std::min(near_depth, d), far_depth = std::max(far_depth, d);
    }
    const double span = std::max(1e-9, double(far_depth - near_depth));
    std::vector<Stroke> out;
    for (const OutlinePath& path : paths) {
      const double length = path.length();
      if (length < min_length_ * scale) continue;
      Stroke s;
      s.id = path.id;
      s.layer = f.layer;
      s.tension = float(tension_);
      s.technique = Technique::Vertical;  // outlines are drawn with the brush upright (5.2)
      s.brush = f.brush;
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
        double t = (path.depth[i] - near_depth) / span;
        double width = width_ * scale * (1 + (far_width_ - 1) * std::clamp(t, 0.0, 1.0));
        // Taper: the brush lands and lifts over `taper` of the length at each end, its pressure
        // rising from a light touch, which narrows the line (eq. 5.6).
        double end = std::min(along, length - along) / std::max(1e-9, taper_ * length);
        double lift = taper_ > 0 ? std::sqrt(std::clamp(end, 0.0, 1.0)) : 1.0;
        double pressure = kLanding + (pressure_ - kLanding) * lift;
        float b = float(width / 2);
        s.points.push_back({path.points[i], b * 0.6f, b, float(pressure), float(ink_)});
      }
      if (s.points.size() >= 2) out.push_back(std::move(s));
    }
    return out;
  }

 private:
  static constexpr double kLanding = 0.12;  // pressure where a line starts and ends
  double width_, far_width_, min_length_, taper_, ink_, pressure_, tension_, spacing_;
  OutlineOptions options_;
};

}  // namespace

StyleInfo tsun_style_outline() {
  return {
      "outline",
      "outline",
      "silhouette and border lines of the terrain (thesis 7.2)",
      {
          ParamDecl::real("width", 2.5, 0, 100,
                          "stroke width in pixels at 1080 lines, nearest to the camera"),
          ParamDecl::real("far_width", 0.45, 0, 1,
                          "width at the farthest terrain, as a fraction of width"),
          ParamDecl::real("min_length", 6, 0, 1e6,
                          "lines shorter than this many pixels (at 1080 lines) are not drawn"),
          ParamDecl::real("taper", 0.15, 0, 0.5,
                          "fraction of a line's length over which each end thins"),
          ParamDecl::real("ink", 0.95, 0, 1, "ink density the brush lays"),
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
      },
      [](const ParamSet& p) { return std::make_unique<OutlineStyle>(p); },
  };
}

}  // namespace tsun
