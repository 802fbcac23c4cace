// ox-hair (niu-mao ts'un): short, dense, fine lines like the hairs of an ox (thesis 3.2). Built
// as a shared library and loaded only through TSUN_PLUGIN_PATH or --plugin-path: the proof that
// a style can live outside tsun.
#include "tsun/style/plugin.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class OxHair : public Style {
 public:
  explicit OxHair(const ParamSet& p) : p_(texture_params_from(p)), length_(p.real("hair_length")) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    const RunOptions o = run_options(p_);
    const DepthRange depths = depth_range(f.terrain);
    const double cut = length_ * width_scale(f);
    std::vector<Stroke> out;
    for (const ScreenRun& run : visible_runs(f, p_.region, o)) {
      if (!keep_run(f, p_, run)) continue;
      // Only the first hair_length of each run: short hairs.
      ScreenRun hair = run;
      hair.points.clear(), hair.depth.clear(), hair.index.clear();
      double along = 0;
      for (size_t i = 0; i < run.points.size() && along <= cut; ++i) {
        if (i > 0) along += (run.points[i] - run.points[i - 1]).length();
        hair.points.push_back(run.points[i]), hair.depth.push_back(run.depth[i]);
        hair.index.push_back(run.index[i]);
      }
      if (hair.points.size() >= 2)
        out.push_back(run_stroke(f, p_, hair, Technique::Vertical, depths));
    }
    return out;
  }

 private:
  TextureParams p_;
  double length_;
};

std::vector<StyleInfo> ox_hair_styles() {
  std::vector<ParamDecl> params = texture_params(0.8, 5, 0);
  params.push_back(
      ParamDecl::real("hair_length", 14, 1, 1000, "pixels (at 1080 lines) of each hair"));
  StyleInfo info{"ox_hair", "ox_hair", "ox-hair ts'un: short, dense, fine lines (3.2); a plugin",
                 params, [](const ParamSet& p) { return std::make_unique<OxHair>(p); }};
  info.needs_surface = true;
  return {info};
}

}  // namespace
}  // namespace tsun

TSUN_PLUGIN(tsun::ox_hair_styles)
