// boneless (mo-gu): no lines, only washes. In image space, D_b is a pixel's distance from the
// nearest contour of a form (the silhouette against the sky or a farther form) and D_w its
// distance to where a form ends below (behind a nearer one, or at the frame's edge); D = D_b / (D_b
// + D_w) sets the tone, darkest at the silhouette, laid in level bands with a very wet brush that
// the diffusion spreads (thesis 7.4.2, Figs 7.9, 7.10).
#include <algorithm>
#include <cmath>
#include <vector>

#include "tsun/style/registry.h"
#include "tsun/style/texture_style.h"

namespace tsun {
namespace {

// Squared Euclidean distance transform of one line (Felzenszwalb and Huttenlocher): f holds 0
// on the set and a large value off it; d gets the squared distance to the nearest set point.
void distance_line(const std::vector<float>& f, std::vector<float>& d, std::vector<int>& v,
                   std::vector<float>& z) {
  const int n = int(f.size());
  int k = 0;
  v[0] = 0, z[0] = -1e30f, z[1] = 1e30f;
  for (int q = 1; q < n; ++q) {
    float s;
    while (true) {
      const int p = v[size_t(k)];
      s = ((f[q] + float(q) * q) - (f[p] + float(p) * p)) / (2.0f * float(q - p));
      if (s > z[size_t(k)] || k == 0) break;
      --k;
    }
    if (s <= z[size_t(k)]) s = z[size_t(k)];
    ++k;
    v[size_t(k)] = q, z[size_t(k)] = s, z[size_t(k) + 1] = 1e30f;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[size_t(k) + 1] < float(q)) ++k;
    const float dq = float(q - v[size_t(k)]);
    d[q] = dq * dq + f[v[size_t(k)]];
  }
}

// Distance in pixels from every pixel to the nearest pixel of `set` (W x H, row-major).
std::vector<float> distance_to(const std::vector<uint8_t>& set, int W, int H) {
  constexpr float kFar = 1e12f;
  std::vector<float> g(set.size());
  for (size_t i = 0; i < set.size(); ++i) g[i] = set[i] ? 0 : kFar;
  const int n = std::max(W, H);
  std::vector<float> f(static_cast<size_t>(n)), d(static_cast<size_t>(n)),
      z(static_cast<size_t>(n) + 1);
  std::vector<int> v(static_cast<size_t>(n));
  for (int x = 0; x < W; ++x) {  // columns, then rows
    f.resize(size_t(H)), d.resize(size_t(H));
    for (int y = 0; y < H; ++y) f[size_t(y)] = g[size_t(y) * W + x];
    distance_line(f, d, v, z);
    for (int y = 0; y < H; ++y) g[size_t(y) * W + x] = d[size_t(y)];
  }
  for (int y = 0; y < H; ++y) {
    f.assign(g.begin() + ptrdiff_t(y) * W, g.begin() + ptrdiff_t(y + 1) * W);
    d.resize(size_t(W));
    distance_line(f, d, v, z);
    for (int x = 0; x < W; ++x) g[size_t(y) * W + x] = std::sqrt(d[size_t(x)]);
  }
  return g;
}

class Boneless : public Style {
 public:
  explicit Boneless(const ParamSet& p)
      : ink_(p.real("ink")),
        light_ink_(p.real("light_ink")),
        band_(p.real("band")),
        wetness_(p.real("wetness")),
        falloff_(p.real("falloff")),
        jump_(p.real("depth_jump")),
        far_fade_(p.real("far_fade")),
        wash_steps_(int(p.integer("wash_steps"))) {}

  std::vector<Stroke> strokes(const FrameView& f) const override {
    const int W = f.camera.width(), H = f.camera.height();
    const ViewBuffers& v = f.view;
    // The forms' contours, where a wash is darkest: terrain beside sky or in front of a farther
    // form (the depth jumps); and where a form ends below, behind a nearer one or at the frame.
    // Distances to both in the picture, every way (not down the column alone, so a peak's steep
    // sides darken as its top does and neighbouring columns agree).
    auto terrain = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < W && y < H && v.face.at(x, y) >= 0;
    };
    auto jump = [&](float a, float b) { return std::abs(a - b) > jump_ * std::min(a, b); };
    std::vector<uint8_t> top(size_t(W) * H, 0), bottom(size_t(W) * H, 0);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (!terrain(x, y)) continue;
        const float d = v.depth.at(x, y);
        bool is_top = y == 0, is_bottom = y == H - 1;
        const int nx[4] = {x, x, x - 1, x + 1}, ny[4] = {y - 1, y + 1, y, y};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= W || ny[k] >= H) continue;
          if (!terrain(nx[k], ny[k])) {
            (k == 1 ? is_bottom : is_top) = true;  // sky beside or above; the end below
            continue;
          }
          const float dn = v.depth.at(nx[k], ny[k]);
          if (jump(d, dn)) (dn > d ? is_top : is_bottom) = true;
        }
        top[size_t(y) * W + x] = is_top, bottom[size_t(y) * W + x] = is_bottom;
      }
    const std::vector<float> to_top = distance_to(top, W, H), to_bottom = distance_to(bottom, W, H);
    // The depth each form fades by: its top's, down each column from the contour it hangs
    // from. A far range's foot is nearer than its crest, so fading pixel by pixel would darken
    // it towards its foot and undo the darkening at its top; fading it as a whole keeps it a
    // flat pale silhouette, darkest along its top. Only so far: ground that runs on towards the
    // camera below a far crest (a valley floor seen over) is a form of its own, faded by its own
    // depth (at most 1.3 times it, so neighbouring columns under different crests agree).
    Grid<float> fade_depth(W, H, 0.0f);
    for (int x = 0; x < W; ++x) {
      float form_top = 0;
      for (int y = 0; y < H; ++y) {
        if (!terrain(x, y)) continue;
        const float d = v.depth.at(x, y);
        if (top[size_t(y) * W + x] || form_top <= 0) form_top = d;
        fade_depth.at(x, y) = std::max(d, std::min(form_top, 1.3f * d));
      }
    }
    Grid<float> D(W, H, -1.0f);
    // Distances under a band's height are one band: a control point that happens to fall on a
    // contour pixel would otherwise take the full tone while its neighbours do not, dotting the
    // contour with dark beads.
    const float least = float(0.5 * std::max(1.0, band_ * width_scale(f)));
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (!terrain(x, y)) continue;
        const float db = std::max(least, to_top[size_t(y) * W + x]),
                    dw = std::max(least, to_bottom[size_t(y) * W + x]);
        D.at(x, y) = db + dw > 0 ? db / (db + dw) : 0;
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
          // Named by band and column, which a frame of another size shares.
          s.id = uint64_t(y / band) * 65536 + uint64_t(x / step);
          s.layer = f.layer;
          s.brush = f.brush;
          s.brush.wetness = float(wetness_);
          s.brush.dry_out = 0;
          s.brush.ink_decreasing = 0;  // the tone comes from D alone, not from the band's length
          // The wash lands at once, `wash_steps` before the diffusion ends: long enough for the
          // bands to run together, not so long that the paper gathers the carbon into its
          // absorbent papels (the longer a wash stays wet on Hsuan paper, the more it mottles).
          lay_before_end(s, f, wash_steps_);
        }
        const float lum = v.luminance.at(x, y);
        // Far ranges keep a pale wash: the flat silhouettes of atmospheric perspective.
        // Squared, like the outline's: a far range has many silhouettes, each darkest at its top.
        const double pale = 1 - far_fade_ * fog_at(f, fade_depth.at(x, y));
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
  int wash_steps_;
};

}  // namespace

StyleInfo tsun_style_boneless() {
  return {
      "boneless",
      "boneless",
      "boneless: washes, darkest at the silhouettes, fading down each ridge (7.4.2)",
      {
          ParamDecl::real("ink", 0.85, 0, 1, "wash tone at the silhouette on black rock"),
          ParamDecl::real("light_ink", 0.4, 0, 1, "tone on white rock, as a fraction"),
          ParamDecl::real("band", 6, 1, 200, "height of each band of wash, pixels at 1080 lines"),
          ParamDecl::real("wetness", 250, 0, 255, "the wash brush's wetness (mu, grey levels)"),
          ParamDecl::real("falloff", 2.5, 0.1, 10, "how fast the tone fades below the silhouette"),
          ParamDecl::real("depth_jump", 0.05, 0, 10,
                          "relative depth step that counts as a silhouette inside the terrain"),
          ParamDecl::real("far_fade", 0.95, 0, 1,
                          "how much of its tone the wash loses where the mist takes all of it"),
          ParamDecl::integer("wash_steps", 4, 0, 100000,
                             "diffusion steps the wash flows: it lands, all at once, this many "
                             "steps before the diffusion ends (longer: softer edges, more mottle)"),
      },
      [](const ParamSet& p) { return std::make_unique<Boneless>(p); }};
}

}  // namespace tsun
