// lotus-leaf (he-ye ts'un): the veins of a lotus leaf: only the streamlines that start on ridge
// faces, `reach` metres down from the ridge, vertical brush (thesis 7.4.2, Fig 7.6). The reach
// is measured on the surface, so a stroke is the same from every camera.
#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class LotusLeaf : public Style {
 public:
  explicit LotusLeaf(const ParamSet& p) : p_(texture_params_from(p)), reach_(p.real("reach")) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.ridges_only = true;
    o.reach = reach_;
    return strokes_along_runs(f, p_, o, Technique::Vertical);
  }

 private:
  TextureParams p_;
  double reach_;
};

}  // namespace

StyleInfo tsun_style_lotus_leaf() {
  // 7 px wide at 1080 lines: a 960x540 frame's 3.5 px veins no longer lay the extra ink that
  // a footprint wider than the line used to add, so they are drawn a little broader.
  std::vector<ParamDecl> params = texture_params(7, 5, 0.2);
  leave_out(params, "ridges_only");  // always on the ridge streamlines
  params.push_back(
      ParamDecl::real("wetness", 110, 0, 255, "the brush's wetness (mu, grey levels)"));
  params.push_back(reach_param(0));
  params.push_back(min_gap_param(0));
  StyleInfo info{
      "lotus_leaf", "lotus_leaf",
      "lotus-leaf ts'un: vein-like strokes down from the ridge faces, vertical brush (7.4.2)",
      params, [](const ParamSet& p) { return std::make_unique<LotusLeaf>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
