// Mi-dot (Mi-dian, after Mi Fu): flat horizontal dabs at the vertices of the streamlines (the
// thesis's ridge streamlines with `from_ridges`; within `reach` of the top, 0: all of each),
// overlapping in rows, longer near the camera and longer and darker near the top (the thesis's
// "distance from the top ridge", read as the dot's share of the way down its own streamline),
// wet brush (thesis 7.4.2, Fig 7.8c). By default on every streamline: on a DEM the ridge faces
// are a few crests, and Mi Fu's dots cover the whole hill, paling down it.
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class MiDot : public Style {
 public:
  explicit MiDot(const ParamSet& p)
      : p_(texture_params_from(p)),
        spacing_(p.real("dot_spacing")),
        length_(p.real("length")),
        reach_(p.real("reach")),
        from_ridges_(p.boolean("from_ridges")) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.min_length = 0;
    o.ridges_only = from_ridges_;
    o.reach = reach_;
    const DepthRange depths = depth_range(f.terrain);
    const double scale = width_scale(f);
    const std::vector<ScreenRun> runs = visible_runs(f, p_.region, o);
    std::vector<Stroke> out;
    for (const DotSite& dot : dot_sites(f, p_, runs, spacing_)) {
      const ScreenRun& run = *dot.run;
      const size_t i = dot.point;
      auto u = [&](uint64_t k) { return random_uniform({f.seed, dot.id, k}); };
      const V2f at = run.points[i];
      // How far down from its ridge the dot is, as a share of its streamline's drawn length
      // (the same from every camera): the dots are longest and darkest on the crest of each
      // hill.
      const double down = run.along(i);
      const double width =
          depth_width(depths, run.depth[i], p_.width * scale, p_.far_width) * pressed(f, p_, run);
      // Longer near the camera and near the ridge top.
      const double len = length_ * width * (0.6 + 0.8 * u(1)) * (1 - 0.6 * down);
      Stroke s = dot_stroke(f, dot.id, p_.wetness);
      // Darkest on the crest, paler down the slope, so each hill's top stands out of the mist.
      const float ink = mark_ink(f, p_, run.luminance, run.depth[i]) * float(1 - 0.55 * down);
      const float b = float(0.5 * width);
      const V2f half(float(0.5 * len), float((u(2) - 0.5) * 0.1 * len));  // nearly level
      const V2f c = at + V2f(float((u(3) - 0.5) * 2 * p_.perturb * scale),
                             float((u(4) - 0.5) * p_.perturb * scale));
      // Flat: the brush laid on and lifted, a dab a quarter as high as it is long at most.
      const float h = std::min(b, float(len / 8));
      StrokePoint left{c - half, h * 0.6f, h * 0.7f, 0.8f, ink}, mid{c, h * 0.6f, h, 1, ink},
          right{c + half, h * 0.6f, h * 0.7f, 0.8f, ink};
      left.along = 0, mid.along = 0.5f, right.along = 1;
      s.points = {left, mid, right};
      out.push_back(std::move(s));
    }
    return out;
  }

 private:
  TextureParams p_;
  double spacing_;
  double length_, reach_;
  bool from_ridges_;
};

}  // namespace

StyleInfo tsun_style_mi_dot() {
  // Streamlines twice as far apart as the other styles': a dot is several times longer than
  // it is high, so rows of dots overlap along and leave paper between them, rather than
  // running into one black mass. None on the flats (ice, valley floors).
  std::vector<ParamDecl> params = texture_params(11, 16, 0);
  set_default(params, "min_slope", 5);
  // A dab is one short level line; which streamlines is from_ridges'.
  leave_out(params, "tension"), leave_out(params, "min_length"), leave_out(params, "ridges_only");
  // Mi Fu's dots cover the hills, lit sides too (paler there).
  set_default(params, "lit_density", 0.35);
  // Rows of dots, not columns: a streamline runs down the slope, so its dots are spaced more
  // than twice their height there and do not run together into upright chains.
  params.push_back(ParamDecl::real("dot_spacing", 24, 1, 1000,
                                   "pixels between dots along a streamline (at 1080 lines)"));
  params.push_back(
      ParamDecl::real("wetness", 170, 0, 255, "the dots' brush wetness (mu, grey levels)"));
  params.push_back(
      ParamDecl::real("length", 3.5, 0.5, 100, "dot length, in stroke widths, on the crest"));
  params.push_back(reach_param(0));
  params.push_back(ParamDecl::boolean(
      "from_ridges", false,
      "dots only on the streamlines that start on a ridge (7.4.2); false: on every streamline, "
      "so the dots cover the hills as Mi Fu's do, darkest at each streamline's top"));
  StyleInfo info{"mi_dot", "mi_dot",
                 "Mi-dot ts'un: short level dabs in rows down the hills, longest and darkest at "
                 "the top (7.4.2)",
                 params, [](const ParamSet& p) { return std::make_unique<MiDot>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
