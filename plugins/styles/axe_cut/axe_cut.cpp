// axe-cut (fu-pi ts'un): short, broad, angular strokes like the marks of an axe on wood, the
// slanted brush laid along stretches of the streamlines (thesis 7.4.2, Fig 7.7).
#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class AxeCut : public Style {
 public:
  explicit AxeCut(const ParamSet& p)
      : p_(texture_params_from(p)), length_(p.real("stroke_length")) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o;
    o.lod_spacing = p_.lod_spacing, o.point_step = p_.point_step, o.min_length = p_.min_length;
    const DepthRange depths = depth_range(f.view);
    const double cut = length_ * width_scale(f);
    std::vector<Stroke> out;
    for (const ScreenRun& run : visible_runs(f, p_.region, o)) {
      if (!keep_run(f, p_, run)) continue;
      // Cut the run into strokes about stroke_length long.
      ScreenRun piece = run;
      piece.points.clear(), piece.depth.clear(), piece.index.clear();
      double along = 0;
      for (size_t i = 0; i < run.points.size(); ++i) {
        if (i > 0) along += (run.points[i] - run.points[i - 1]).length();
        piece.points.push_back(run.points[i]), piece.depth.push_back(run.depth[i]);
        piece.index.push_back(run.index[i]);
        if ((along >= cut || i + 1 == run.points.size()) && piece.points.size() >= 2) {
          piece.id = (uint64_t(run.streamline) << 20) + piece.index.front();
          out.push_back(run_stroke(f, p_, piece, Technique::Slanted, depths));
          piece.points = {run.points[i]}, piece.depth = {run.depth[i]},
          piece.index = {run.index[i]};
          along = 0;
        }
      }
    }
    return out;
  }

 private:
  TextureParams p_;
  double length_;
};

}  // namespace

StyleInfo tsun_style_axe_cut() {
  std::vector<ParamDecl> params = texture_params(7, 16, 0.2);
  params.push_back(ParamDecl::real("stroke_length", 40, 2, 10000,
                                   "pixels (at 1080 lines) of streamline per axe-cut stroke"));
  StyleInfo info{
      "axe_cut", "axe_cut",
      "axe-cut ts'un: short broad strokes of the slanted brush along the streamlines (7.4.2)",
      params, [](const ParamSet& p) { return std::make_unique<AxeCut>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
