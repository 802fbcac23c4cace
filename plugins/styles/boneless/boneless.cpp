// boneless (mo-gu): no lines, only washes. In image space, D_b is a pixel's distance down from
// the silhouette above it and D_w its distance to the boundary below (the next silhouette or
// the terrain's edge); D = D_b / (D_b + D_w) sets the tone, darkest at the silhouette, laid in
// level bands with a very wet brush that the diffusion spreads (thesis 7.4.2, Figs 7.9, 7.10).
#include <cmath>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

class Boneless : public Style {
 public:
  explicit Boneless(const ParamSet& p)
      : ink_(p.real("ink")),
        light_ink_(p.real("light_ink")),
        band_(p.real("band")),
        wetness_(p.real("wetness")),
        falloff_(p.real("falloff")),
        jump_(p.real("depth_jump")),
        far_fade_(p.real("far_fade")) {}

  std::vector<Stroke> strokes(const FrameView& f) const override {
    const int W = f.camera.width(), H = f.camera.height();
    const ViewBuffers& v = f.view;
    // Boundaries in each column: where terrain begins below the sky or an occluding ridge
    // (the depth jumps), and where it ends.
    Grid<float> D(W, H, -1.0f);
    for (int x = 0; x < W; ++x) {
      int start = -1;
      for (int y = 0; y <= H; ++y) {
        const bool terrain = y < H && v.face.at(x, y) >= 0;
        const bool jump = terrain && start >= 0 && y > 0 && v.face.at(x, y - 1) >= 0 &&
                          std::abs(v.depth.at(x, y) - v.depth.at(x, y - 1)) >
                              jump_ * std::min(v.depth.at(x, y), v.depth.at(x, y - 1));
        if ((!terrain || jump) && start >= 0) {
          for (int r = start; r < y; ++r) {
            const float db = float(r - start), dw = float(y - 1 - r);
            D.at(x, r) = db + dw > 0 ? db / (db + dw) : 0;
          }
          start = -1;
        }
        if (terrain && start < 0) start = y;
      }
    }
    // Level bands of wash: along each band row, a stroke over each run of terrain, its ink at
    // each control point from D (and the luminance).
    const double scale = width_scale(f);
    const int band = std::max(1, int(std::lround(band_ * scale)));
    const int step = std::max(2, band);
    std::vector<Stroke> out;
    for (int y = band / 2; y < H; y += band) {
      Stroke s;
      auto flush = [&] {
        if (s.points.size() >= 2) out.push_back(std::move(s));
        s = Stroke{};
      };
      for (int x = 0; x < W; x += step) {
        const float d = D.at(x, y);
        if (d < 0) {
          flush();
          continue;
        }
        if (s.points.empty()) {
          s.id = uint64_t(y) * 65536 + uint64_t(x);
          s.layer = f.layer;
          s.brush = f.brush;
          s.brush.wetness = float(wetness_);
          s.brush.dry_out = 0;
        }
        const float lum = v.luminance.at(x, y);
        // Far ranges keep a pale wash: the flat silhouettes of atmospheric perspective.
        // Squared, like the outline's: a far range has many silhouettes, each darkest at its top.
        const double pale = 1 - far_fade_ * fog_at(f, v.depth.at(x, y));
        const float ink = float(ink_ * std::pow(1 - d, falloff_) * pale * pale) *
                          float(light_ink_ + (1 - light_ink_) * (1 - lum));
        const float b = float(0.6 * band);
        s.points.push_back({V2f(x + 0.5f, y + 0.5f), float(0.6 * step), b, 1, ink});
      }
      flush();
    }
    return out;
  }

 private:
  double ink_, light_ink_, band_, wetness_, falloff_, jump_, far_fade_;
};

}  // namespace

StyleInfo tsun_style_boneless() {
  return {
      "boneless",
      "boneless",
      "boneless: washes, darkest at the silhouettes, fading down each ridge (7.4.2)",
      {
          ParamDecl::real("ink", 0.5, 0, 1, "wash tone at the silhouette on black rock"),
          ParamDecl::real("light_ink", 0.4, 0, 1, "tone on white rock, as a fraction"),
          ParamDecl::real("band", 6, 1, 200, "height of each band of wash, pixels at 1080 lines"),
          ParamDecl::real("wetness", 250, 0, 255, "the wash brush's wetness (mu, grey levels)"),
          ParamDecl::real("falloff", 1.5, 0.1, 10, "how fast the tone fades below the silhouette"),
          ParamDecl::real("depth_jump", 0.05, 0, 10,
                          "relative depth step that counts as a silhouette inside the terrain"),
          ParamDecl::real("far_fade", 0.8, 0, 1,
                          "how much of its tone the wash loses where the mist takes all of it"),
      },
      [](const ParamSet& p) { return std::make_unique<Boneless>(p); }};
}

}  // namespace tsun
