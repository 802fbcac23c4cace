// axe-cut (fu-pi ts'un): short, broad, angular strokes like the marks of an axe on wood, the
// slanted brush laid along stretches of the streamlines (thesis 7.4.2, Fig 7.7).
#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class AxeCut : public Style {
 public:
  explicit AxeCut(const ParamSet& p)
      : p_(texture_params_from(p)), points_(int(p.integer("stroke_points"))) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    const RunOptions o = run_options(p_);
    const DepthRange depths = depth_range(f.view);
    std::vector<Stroke> out;
    for (const ScreenRun& run : visible_runs(f, p_.region, o)) {
      if (!keep_run(f, p_, run)) continue;
      // Cut the run into strokes at fixed points of the streamline, so the cuts (and the
      // strokes' ids) stay put from frame to frame.
      ScreenRun piece = run;
      piece.points.clear(), piece.depth.clear(), piece.index.clear();
      for (size_t i = 0; i < run.points.size(); ++i) {
        piece.points.push_back(run.points[i]), piece.depth.push_back(run.depth[i]);
        piece.index.push_back(run.index[i]);
        const bool cut = run.index[i] % uint32_t(points_ * p_.point_step) == 0;
        if ((cut || i + 1 == run.points.size()) && piece.points.size() >= 2) {
          piece.id = (uint64_t(run.streamline) << 20) +
                     piece.index.front() / uint32_t(points_ * p_.point_step);  // which cut
          out.push_back(run_stroke(f, p_, piece, Technique::Slanted, depths));
          piece.points = {run.points[i]}, piece.depth = {run.depth[i]},
          piece.index = {run.index[i]};
        }
      }
    }
    return out;
  }

 private:
  TextureParams p_;
  int points_;
};

}  // namespace

StyleInfo tsun_style_axe_cut() {
  std::vector<ParamDecl> params = texture_params(7, 16, 0.2);
  params.push_back(ParamDecl::integer("stroke_points", 4, 1, 10000,
                                      "kept streamline points per axe-cut stroke"));
  StyleInfo info{
      "axe_cut", "axe_cut",
      "axe-cut ts'un: short broad strokes of the slanted brush along the streamlines (7.4.2)",
      params, [](const ParamSet& p) { return std::make_unique<AxeCut>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
