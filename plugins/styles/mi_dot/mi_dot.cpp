// Mi-dot (Mi-dian, after Mi Fu): short horizontal dabs at the vertices of the ridge
// streamlines within `reach` of the ridge, longer near the camera and near the top ridge, wet
// brush (thesis 7.4.2, Fig 7.8c).
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class MiDot : public Style {
 public:
  explicit MiDot(const ParamSet& p)
      : p_(texture_params_from(p)),
        every_(int(p.integer("every"))),
        wetness_(p.real("wetness")),
        length_(p.real("length")),
        reach_(p.real("reach")) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.min_length = 0;
    o.ridges_only = true;
    o.reach = reach_;
    const DepthRange depths = depth_range(f.view);
    const double scale = width_scale(f);
    // The top ridge: in each column, the first row with terrain.
    const int W = f.camera.width(), H = f.camera.height();
    std::vector<int> top(size_t(W), H);
    for (int x = 0; x < W; ++x)
      for (int y = 0; y < H; ++y)
        if (f.view.face.at(x, y) >= 0) {
          top[size_t(x)] = y;
          break;
        }
    const std::vector<ScreenRun> runs = visible_runs(f, p_.region, o);
    std::vector<Stroke> out;
    for (const DotSite& dot : dot_sites(f, p_, runs, every_)) {
      const ScreenRun& run = *dot.run;
      const size_t i = dot.point;
      auto u = [&](uint64_t k) { return random_uniform({f.seed, dot.id, k}); };
      const V2f at = run.points[i];
      const int x = std::clamp(int(at.x), 0, W - 1);
      const double below_top = std::max(0.0, double(at.y) - top[size_t(x)]) / (0.1 * H);
      const double width = depth_width(depths, run.depth[i], p_.width * scale, p_.far_width);
      // Longer near the camera and near the top ridge.
      const double len = length_ * width * (0.6 + 0.8 * u(1)) / (1 + below_top);
      Stroke s = dot_stroke(f, dot.id, wetness_);
      const float ink = tone(float(p_.ink), run.luminance, float(p_.light_ink));
      const float b = float(0.5 * width);
      const V2f half(float(0.5 * len), float((u(2) - 0.5) * 0.1 * len));  // nearly level
      const V2f c = at + V2f(float((u(3) - 0.5) * 2 * p_.perturb * scale), 0);
      s.points = {{c - half, b * 0.6f, b, 0.8f, ink},
                  {c, b * 0.6f, b, 1, ink},
                  {c + half, b * 0.6f, b, 0.8f, ink}};
      out.push_back(std::move(s));
    }
    return out;
  }

 private:
  TextureParams p_;
  int every_;
  double wetness_, length_, reach_;
};

}  // namespace

StyleInfo tsun_style_mi_dot() {
  std::vector<ParamDecl> params = texture_params(7, 10, 0);
  params.push_back(
      ParamDecl::integer("every", 2, 1, 1000, "a dot every n-th kept streamline point"));
  params.push_back(
      ParamDecl::real("wetness", 170, 0, 255, "the dots' brush wetness (mu, grey levels)"));
  params.push_back(
      ParamDecl::real("length", 3, 0.5, 100, "dot length, in stroke widths, near the top"));
  params.push_back(reach_param(300));
  StyleInfo info{
      "mi_dot", "mi_dot",
      "Mi-dot ts'un: short level dabs along the ridges, larger near the top ridge (7.4.2)", params,
      [](const ParamSet& p) { return std::make_unique<MiDot>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
