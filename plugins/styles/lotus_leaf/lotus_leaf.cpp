// lotus-leaf (he-ye ts'un): the veins of a lotus leaf: only the streamlines that start on ridge
// faces, as far as they run over ridge faces, vertical brush (thesis 7.4.2, Fig 7.6).
#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class LotusLeaf : public Style {
 public:
  explicit LotusLeaf(const ParamSet& p) : p_(texture_params_from(p)) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.ridges_only = true;
    o.on_ridges = true;
    return strokes_along_runs(f, p_, o, Technique::Vertical);
  }

 private:
  TextureParams p_;
};

}  // namespace

StyleInfo tsun_style_lotus_leaf() {
  StyleInfo info{
      "lotus_leaf", "lotus_leaf",
      "lotus-leaf ts'un: vein-like strokes down from the ridge faces, vertical brush (7.4.2)",
      texture_params(2.0, 6, 0.2),
      [](const ParamSet& p) { return std::make_unique<LotusLeaf>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
