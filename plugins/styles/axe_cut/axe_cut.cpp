// axe-cut (fu-pi ts'un): short, broad wedges like the marks of an axe on wood: the brush laid on
// its side (the slanted brush, tip on one edge: that edge hard, the other breaking into flying
// white) and dragged a short way down the streamline, broad where it lands and narrowing as it
// lifts (thesis 3, 7.4.2, Fig 7.7).
#include <algorithm>
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class AxeCut : public Style {
 public:
  explicit AxeCut(const ParamSet& p)
      : p_(texture_params_from(p)),
        length_(p.real("length")),
        spacing_(p.real("spacing")),
        lean_(p.real("lean") * M_PI / 180),
        bite_(p.real("bite")),
        dry_out_(p.real("dry_out")),
        wet_steps_(int(p.integer("wet_steps"))) {}
  std::vector<Stroke> strokes(const FrameView& f) const override {
    RunOptions o = run_options(p_);
    o.min_length = 0;
    o.bundle = 0;  // a chop is broad already: no strokes beside it
    const DepthRange depths = depth_range(f.terrain);
    const double scale = width_scale(f);
    const std::vector<ScreenRun> runs = visible_runs(f, p_.region, o);
    std::vector<Stroke> out;
    // Each wedge starts at a fixed point of its streamline (chosen like a dot's place), so it
    // is the same wedge on every frame; it runs on down the run for its length on screen.
    for (const DotSite& site : dot_sites(f, p_, runs, spacing_ * p_.width)) {
      const ScreenRun& run = *site.run;
      auto u = [&](uint64_t k) { return random_uniform({f.seed, site.id, k, 0x617865}); };
      const double width =
          depth_width(depths, run.depth[site.point], p_.width * scale, p_.far_width) *
          pressed(f, p_, run) * (0.75 + 0.5 * u(1));
      const double length = length_ * width * (0.7 + 0.6 * u(2));
      Stroke s;
      s.id = site.id;
      s.layer = f.layer;
      s.technique = Technique::Slanted;
      s.tension = float(p_.tension);
      s.brush = f.brush;
      s.brush.wetness = float(p_.wetness);
      s.brush.dry_out = float(dry_out_);
      // A dry side brush hardly spreads on the paper: the chop lands `wet_steps` before the
      // diffusion ends, so its bristle streaks and flying white stay (a chop left to flow for
      // the whole diffusion blurred into a grey patch with dark rims).
      lay_before_end(s, f, wet_steps_);
      // The slanted pressure (eqs. 5.7, 5.8) scaled: above 1 it saturates, so the chop lands at
      // full breadth at once and keeps it, then lifts ragged.
      s.brush.k1 *= float(bite_), s.brush.k2 *= float(bite_), s.brush.k3 *= float(bite_);
      // Each wedge a little lighter or darker than the next, so overlapping ones show their
      // planes rather than one black mass.
      const float ink =
          mark_ink(f, p_, run.luminance, run.depth[site.point]) * float(0.75 + 0.25 * u(6));
      const V2f shift(float((u(4) - 0.5) * 2 * p_.perturb * scale),
                      float((u(5) - 0.5) * 2 * p_.perturb * scale));
      // Down the streamline's direction on screen where it lands.
      const size_t i0 = site.point, i1 = std::min(run.points.size() - 1, i0 + 2);
      const size_t j0 = i1 > i0 ? i0 : (i0 > 0 ? i0 - 1 : i0);
      V2f down = run.points[i1] - run.points[j0];
      if (down.length() < 1e-3f) continue;
      down.normalize();
      // The brush's tip (the hard edge) on the chop's upper side, towards the crest it hangs
      // from, the dry heel breaking up down the face; so all the chops of a face are cut the
      // same way and show its plane. Seen along the motion, the left side is (dy, -dx).
      s.brush.tip = down.x >= 0 ? TipSide::Left : TipSide::Right;
      // Leaning away from the tip (the brush is pulled by its heel), and sweeping on towards
      // the heel as it lifts: a wedge, broad where it lands and narrowing to the lift.
      const double heel = s.brush.tip == TipSide::Left ? 1 : -1;
      const double lean = heel * lean_ * (0.5 + u(7));
      const float c = float(std::cos(lean)), sn = float(std::sin(lean));
      const V2f dir(c * down.x - sn * down.y, sn * down.x + c * down.y);
      const V2f to_heel = V2f(-dir.y, dir.x) * float(heel);  // the right side of the motion
      const V2f start = run.points[i0] + shift;
      constexpr int kPoints = 5;
      for (int k = 0; k < kPoints; ++k) {
        const float t = float(k) / float(kPoints - 1);
        const float b = float(0.5 * width) * (1 - 0.45f * t * t);
        const V2f at = start + dir * float(t * length) + to_heel * float(0.15 * length * t * t);
        StrokePoint point{at, float(0.25 * width), b, 1, ink};
        point.along = t;
        s.points.push_back(point);
      }
      // Not where the chop would leave the rock it stands on (past the silhouette or the frame).
      const V2f end = s.points.back().position;
      const int ex = int(std::floor(end.x)), ey = int(std::floor(end.y));
      if (!f.view.depth.contains(ex, ey) || !std::isfinite(f.view.depth.at(ex, ey))) continue;
      out.push_back(std::move(s));
    }
    return not_piled(f, std::move(out), 0.8 * p_.width * scale);
  }

  // A painter lays chops beside each other, not on top: in an order of their own (a hash of the
  // id, so the same on every frame), a chop is kept unless a kept one already landed in its cell
  // of the picture. Shaded rock then shows its planes of chops, not one black mass.
  static std::vector<Stroke> not_piled(const FrameView& f, std::vector<Stroke> chops, double cell) {
    cell = std::max(2.0, cell);
    const int cw = int(std::ceil(f.camera.width() / cell)) + 1;
    const int ch = int(std::ceil(f.camera.height() / cell)) + 1;
    std::vector<uint8_t> landed(size_t(cw) * size_t(ch), 0);
    std::vector<std::pair<uint64_t, size_t>> order;
    for (size_t i = 0; i < chops.size(); ++i)
      order.push_back({random_bits({f.seed, chops[i].id, 0x70696c65}), i});
    std::sort(order.begin(), order.end());
    std::vector<uint8_t> keep(chops.size(), 0);
    for (const auto& [priority, i] : order) {
      const V2f at = chops[i].points.front().position;
      const int x = std::clamp(int(at.x / cell), 0, cw - 1),
                y = std::clamp(int(at.y / cell), 0, ch - 1);
      uint8_t& taken = landed[size_t(y) * size_t(cw) + size_t(x)];
      if (!taken) taken = 1, keep[i] = 1;
    }
    std::vector<Stroke> out;
    for (size_t i = 0; i < chops.size(); ++i)
      if (keep[i]) out.push_back(std::move(chops[i]));
    return out;
  }

 private:
  TextureParams p_;
  double length_, spacing_, lean_, bite_, dry_out_;
  int wet_steps_;
};

}  // namespace

StyleInfo tsun_style_axe_cut() {
  // Chops 48 px apart at 1080 lines (a 960x540 frame had 28 of its own pixels, before spacing
  // was measured at 1080 lines): closer, neighbouring wedges run into long bands; farther,
  // too few are left for each to keep its name from frame to frame.
  std::vector<ParamDecl> params = texture_params(52, 48, 0.2);
  // Broad chops overlap soon: fewer extra levels in shade, so shaded rock shows its planes
  // rather than one black mass.
  set_default(params, "dark_detail", 0.5);
  leave_out(params, "min_length");  // a chop has its own length
  // A chop is laid with a loaded brush, dark and whole even on lit rock: pale chops break
  // into specks and rims on the paper and no longer read as cuts.
  set_default(params, "ink", 1);
  set_default(params, "light_ink", 0.8);
  // Axe-cut is for hard, steep rock faces: none on glaciers, valley floors and gentle slopes.
  set_default(params, "min_slope", 12);
  params.push_back(ParamDecl::integer(
      "wet_steps", 7, 0, 100000,
      "diffusion steps a chop stays wet: it lands that many before the diffusion ends"));
  params.push_back(ParamDecl::real("length", 1.1, 0.2, 20,
                                   "wedge length along the streamline, in wedge widths"));
  params.push_back(ParamDecl::real(
      "spacing", 3, 0.1, 100,
      "wedges start this many widths apart along a streamline (at 1080 lines, nearest)"));
  params.push_back(ParamDecl::real(
      "lean", 25, 0, 90,
      "degrees the chops turn from the streamline, away from the brush's tip (half to 1.5x)"));
  params.push_back(ParamDecl::real(
      "wetness", 70, 0, 255,
      "the chops' brush wetness (mu, grey levels): drier than the lines, so edges stay hard"));
  params.push_back(ParamDecl::real(
      "bite", 3, 0.1, 20,
      "how hard the slanted brush presses: scales its pressure (eqs. 5.7, 5.8); above 1 the chop "
      "keeps its full breadth for most of its length"));
  params.push_back(ParamDecl::real(
      "dry_out", 60, 0, 255,
      "the chops' brush dry-out (delta-d, grey levels): flying white on the edge away from the "
      "tip, growing as the chop lifts"));
  StyleInfo info{"axe_cut", "axe_cut",
                 "axe-cut ts'un: short broad wedges of the slanted brush, hard on one edge, "
                 "dragged down the streamlines (7.4.2)",
                 params, [](const ParamSet& p) { return std::make_unique<AxeCut>(p); }};
  info.needs_surface = true;
  return info;
}

}  // namespace tsun
