// raindrop (yu-dian ts'un): short upright dabs, the brush tip pressed straight down and drawn a
// little way, at the vertices of the visible streamlines, their places perturbed, their size from
// depth and chance, laid with a wet brush (thesis 3, 7.4.2, Fig 7.8b). Upright on the picture, as
// rain falls, whatever way the streamline runs.
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class Raindrop : public Style {
 public:
  explicit Raindrop(const ParamSet& p)
      : p_(texture_params_from(p)),
        spacing_(p.real("dot_spacing")),
        length_(p.real("length")),
        lean_(p.real("lean") * M_PI / 180) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.min_length = 0;
    const DepthRange depths = depth_range(f.terrain);
    const double scale = width_scale(f);
    const std::vector<ScreenRun> runs = visible_runs(f, p_.region, o);
    std::vector<Stroke> out;
    for (const DotSite& dot : dot_sites(f, p_, runs, spacing_)) {
      const ScreenRun& run = *dot.run;
      const size_t i = dot.point;
      auto u = [&](uint64_t k) { return random_uniform({f.seed, dot.id, k}); };
      // Size: the depth's width, pressed wider on dark rock, and chance (0.6 to 1.4 of it).
      const double size = depth_width(depths, run.depth[i], p_.width * scale, p_.far_width) *
                          pressed(f, p_, run) * (0.6 + 0.8 * u(1));
      const V2f at = run.points[i] + V2f(float((u(2) - 0.5) * 2 * p_.perturb * scale),
                                         float((u(3) - 0.5) * 2 * p_.perturb * scale));
      // Upright, leaning a little either way; pressed at the top, lifting below.
      const double angle = (u(4) - 0.5) * 2 * lean_;
      const V2f down(float(std::sin(angle)), float(std::cos(angle)));
      const V2f half = down * float(0.5 * length_ * size);
      Stroke s = dot_stroke(f, dot.id, p_.wetness);
      const float ink = mark_ink(f, p_, run.luminance, run.depth[i]);
      const float b = float(0.5 * size);
      StrokePoint top{at - half, b * 0.8f, b, 1, ink},
          bottom{at + half, b * 0.5f, b * 0.55f, 0.8f, ink};
      top.along = 0, bottom.along = 1;
      s.points = {top, bottom};
      out.push_back(std::move(s));
    }
    return out;
  }

 private:
  TextureParams p_;
  double spacing_;
  double length_, lean_;
};

}  // namespace

StyleInfo tsun_style_raindrop() {
  std::vector<ParamDecl> params = texture_params(9, 12, 0);
  set_default(params, "min_slope", 8);  // rock, not the flats: those stay bare paper
  leave_out(params, "tension"), leave_out(params, "min_length");  // a dab is one short line
  params.push_back(ParamDecl::real("dot_spacing", 18, 1, 1000,
                                   "pixels between dots along a streamline (at 1080 lines)"));
  params.push_back(
      ParamDecl::real("wetness", 160, 0, 255, "the dots' brush wetness (mu, grey levels)"));
  params.push_back(ParamDecl::real("length", 2.1, 0.5, 20, "dab length, in dab widths"));
  params.push_back(ParamDecl::real("lean", 12, 0, 90,
                                   "dabs lean up to this many degrees from upright, either way"));
  StyleInfo info{"raindrop", "raindrop",
                 "raindrop ts'un: short upright wet dabs at streamline vertices, larger near the "
                 "camera (7.4.2)",
                 params, [](const ParamSet& p) { return std::make_unique<Raindrop>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
