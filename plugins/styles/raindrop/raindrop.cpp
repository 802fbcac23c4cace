// raindrop (yu-dian ts'un): dots at the vertices of the visible streamlines, their places
// perturbed, their size from depth and chance, laid with a wet brush (thesis 7.4.2, Fig 7.8b).
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class Raindrop : public Style {
 public:
  explicit Raindrop(const ParamSet& p)
      : p_(texture_params_from(p)), spacing_(p.real("dot_spacing")), wetness_(p.real("wetness")) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.min_length = 0;
    const DepthRange depths = depth_range(f.view);
    const double scale = width_scale(f);
    const std::vector<ScreenRun> runs = visible_runs(f, p_.region, o);
    std::vector<Stroke> out;
    for (const DotSite& dot : dot_sites(f, p_, runs, spacing_)) {
      const ScreenRun& run = *dot.run;
      const size_t i = dot.point;
      auto u = [&](uint64_t k) { return random_uniform({f.seed, dot.id, k}); };
      // Size: the depth's width, and chance (0.6 to 1.4 of it).
      const double size =
          depth_width(depths, run.depth[i], p_.width * scale, p_.far_width) * (0.6 + 0.8 * u(1));
      const V2f at = run.points[i] + V2f(float((u(2) - 0.5) * 2 * p_.perturb * scale),
                                         float((u(3) - 0.5) * 2 * p_.perturb * scale));
      const double angle = 2 * M_PI * u(4);
      const V2f step(float(0.25 * size * std::cos(angle)), float(0.25 * size * std::sin(angle)));
      Stroke s = dot_stroke(f, dot.id, wetness_);
      const float ink = mark_ink(f, p_, run.luminance, run.depth[i]);
      const float b = float(0.5 * size);
      s.points = {{at - step, b * 0.8f, b, 0.9f, ink}, {at + step, b * 0.8f, b, 0.9f, ink}};
      out.push_back(std::move(s));
    }
    return out;
  }

 private:
  TextureParams p_;
  double spacing_;
  double wetness_;
};

}  // namespace

StyleInfo tsun_style_raindrop() {
  std::vector<ParamDecl> params = texture_params(9, 12, 0);
  params.push_back(ParamDecl::real("dot_spacing", 14, 1, 1000,
                                   "pixels between dots along a streamline (at 1080 lines)"));
  params.push_back(
      ParamDecl::real("wetness", 160, 0, 255, "the dots' brush wetness (mu, grey levels)"));
  StyleInfo info{"raindrop", "raindrop",
                 "raindrop ts'un: wet dots at streamline vertices, larger near the camera (7.4.2)",
                 params, [](const ParamSet& p) { return std::make_unique<Raindrop>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
