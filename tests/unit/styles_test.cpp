// The ts'un styles on the sample at a small size, checked by their rules: where each puts ink,
// how luminance sets its density, frame coherence.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "tsun/output/colour.h"
#include "tsun/render/frame.h"
#include "tsun/surface/analysis.h"
#include "tsun/surface/surface_cache.h"
#include "tsun/terrain/registry.h"

namespace tsun {
namespace {

// The sample at 480x270 with one style; frames rendered on demand.
struct Sample {
  StyleRegistry styles = builtin_styles();
  TerrainReaderRegistry readers = builtin_terrain_readers();
  Scene scene;
  Terrain terrain;
  SurfaceAnalysis surface;
  explicit Sample(const std::string& style_list)
      : scene(
            load_scene(std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river.yaml",
                       {{"render.width", "480"}, {"render.height", "270"}, {"styles", style_list}},
                       styles, readers)),
        terrain(load_terrain(readers, scene.terrain, Log())),
        surface(cached_analysis(terrain.mesh, surface_params_from(scene.surface))) {}
  // Through the tests' shared cache (tests/CMakeLists.txt): each test is a process of its own.
  static SurfaceAnalysis cached_analysis(const TriangleMesh& mesh, const SurfaceParams& params) {
    const std::string path = fmt::format("{}/surface-{:016x}.tsurf", TSUN_TEST_CACHE_DIR,
                                         surface_cache_key(mesh, params));
    return cached_surface_analysis(mesh, params, path, Log());
  }
};

Sample& sample() {
  // Axe-cut on every slope: at its default min_slope this small frame of the Li River sees too
  // few chops for the tests of ids and widths between frames to mean much.
  static Sample s(
      "[{style: outline}, {style: hemp_fiber}, {style: lotus_leaf}, "
      "{style: axe_cut, min_slope: 0}, {style: raindrop}, {style: mi_dot}, {style: boneless}]");
  return s;
}

struct Frame {
  ViewBuffers view;
  std::vector<std::vector<Stroke>> strokes;  // per style
};

// The sample's frame `number` traced and shaded, ready for styles to paint. `fog` false: the
// frame without mist, for tests of how a style follows depth or silhouettes alone (with it, far
// marks also pale and thin out with the mist).
struct ShadedView {
  Sample& s;
  ColourManager colour{find_ocio_config("")};
  Shot shot;
  int number;
  ViewCamera camera;
  ViewBuffers view;
  Shading shading;
  ShadedView(Sample& sample, int frame, bool fog = true)
      : s(sample),
        shot(s.scene, s.terrain, s.styles, colour),
        number(frame),
        camera(shot.camera(frame)),
        view(trace_view(s.terrain.mesh, camera)),
        shading(shot.shading(view, camera)) {
    shot.set_surface(&s.surface);
    shading.fog = shading.fog && fog;
    shade_view(view, camera, shading);
  }
  // What style `info` with `params` paints on it, as the scene's style `index` would.
  std::vector<Stroke> paint(const StyleInfo& info, const ParamSet& params, int index = 0,
                            int diffusion_steps = 40) const {
    FrameView fv{
        s.terrain,  camera,  view, s.scene.seed, number, index, shot.styles()[size_t(index)].brush,
        &s.surface, &shading};
    fv.diffusion_steps = diffusion_steps;
    return info.create(params)->strokes(fv);
  }
};

Frame frame(int number, bool fog = true) {
  const ShadedView v(sample(), number, fog);
  Frame f{v.view, {}};
  for (size_t i = 0; i < v.shot.styles().size(); ++i) {
    FrameView fv{
        v.s.terrain,  v.camera,  v.view, v.s.scene.seed, number, int(i), v.shot.styles()[i].brush,
        &v.s.surface, &v.shading};
    f.strokes.push_back(v.shot.styles()[i].style->strokes(fv));
  }
  return f;
}

enum StyleIndex { kOutline, kHemp, kLotus, kAxe, kRaindrop, kMiDot, kBoneless };

TEST(Styles, HempFiberStrokesRunAlongTheProjectedStreamlines) {
  Sample& s = sample();
  ColourManager colour(find_ocio_config(""));
  Shot shot(s.scene, s.terrain, s.styles, colour);
  const ViewCamera camera = shot.camera(1);
  Frame f = frame(1);
  ASSERT_GE(f.strokes[kHemp].size(), 20u);
  // A control point lies within the perturbation (1.5 px at 1080 lines, per axis) of its own
  // streamline's projected point, and the stroke runs the streamline's way.
  const double slack = 1.5 * 270 / 1080.0 * std::sqrt(2.0) + 1e-3;
  size_t points = 0, along = 0;
  for (const Stroke& st : f.strokes[kHemp]) {
    // A bundle's strokes beside its streamline (on this quarter-size frame the level of detail
    // asks for more than the surface's finest level) run offset from it, so only the
    // streamline's own stroke is checked.
    if (st.id >> 56) continue;
    const size_t line = st.id >> 20;
    std::vector<V2d> projected;
    for (const V3f& q : trace_streamline(s.surface, s.terrain.mesh, line))
      projected.push_back(camera.camera_to_pixel(camera.to_camera(to_d(q))));
    std::vector<size_t> nearest;
    for (const StrokePoint& p : st.points) {
      double best = INFINITY;
      size_t at = 0;
      for (size_t k = 0; k < projected.size(); ++k) {
        const double d = (projected[k] - V2d(p.position.x, p.position.y)).length();
        if (d < best) best = d, at = k;
      }
      EXPECT_LE(best, slack) << "stroke " << st.id;
      nearest.push_back(at);
      ++points;
    }
    // Its points follow the streamline's order, start to end (but where the perturbation moves
    // a point nearer the streamline's previous point, both within a pixel or so on screen).
    for (size_t i = 1; i < nearest.size(); ++i) along += nearest[i] >= nearest[i - 1];
    points -= 1;
  }
  EXPECT_GE(double(along), 0.98 * double(points));
}

// Fall lines gather in the gullies: hemp-fiber's `min_gap` ends a line where it joins one
// painted before it. Only ends move (each kept stroke is a start of the same stroke without the
// limit: same id, same first points), and far less of the lines' length lies beside another.
TEST(Styles, HempFiberLinesEndWhereTheyJoinAnother) {
  const ShadedView v(sample(), 1);
  const StyleInfo* info = v.s.styles.find("hemp_fiber");
  ASSERT_NE(info, nullptr);
  const double gap_1080 = 16, gap = gap_1080 * 270 / 1080.0;  // 4 px in this 480x270 frame
  auto paint = [&](double min_gap) {
    ParamSet p = info->defaults();
    p.set("min_gap", min_gap);
    return v.paint(*info, p);
  };
  const std::vector<Stroke> free = paint(0), thinned = paint(gap_1080);
  ASSERT_GE(thinned.size(), 20u);
  for (const Stroke& t : thinned) {
    bool prefix = false;
    for (const Stroke& f : free)
      if (f.id == t.id && f.points.size() >= t.points.size()) {
        bool same = true;
        for (size_t i = 0; i < t.points.size(); ++i)
          same = same && (f.points[i].position - t.points[i].position).length() < 1e-4f;
        prefix = prefix || same;
      }
    EXPECT_TRUE(prefix) << "stroke " << t.id << " is not a start of its unlimited self";
  }
  // The share of the lines' length (sampled every half pixel) within half the gap of another.
  auto beside = [&](const std::vector<Stroke>& strokes) {
    double near = 0, all = 0;
    for (size_t a = 0; a < strokes.size(); ++a)
      for (size_t i = 0; i + 1 < strokes[a].points.size(); ++i) {
        const V2f p = strokes[a].points[i].position, q = strokes[a].points[i + 1].position;
        const int steps = 1 + int(2 * (q - p).length());
        for (int k = 0; k < steps; ++k) {
          const V2f x = p + (q - p) * (float(k) / float(steps));
          bool close = false;
          for (size_t b = 0; b < strokes.size() && !close; ++b) {
            if (strokes[b].id == strokes[a].id) continue;
            for (size_t j = 0; j + 1 < strokes[b].points.size() && !close; ++j) {
              const V2f u = strokes[b].points[j].position,
                        d = strokes[b].points[j + 1].position - u;
              const float t = std::clamp((x - u).dot(d) / std::max(1e-9f, d.dot(d)), 0.0f, 1.0f);
              close = (x - (u + d * t)).length() < 0.5 * gap;
            }
          }
          near += close, all += 1;
        }
      }
    return near / std::max(1.0, all);
  };
  const double before = beside(free), after = beside(thinned);
  EXPECT_LT(after, 0.5 * before) << "beside another: " << before << " without the limit";
}

// Lotus-leaf strokes stand on the ridges: each starts on a ridge face (within its own half
// width of one) and runs down from it. (Issue 15 makes them run on towards the ravine, so most
// of a stroke's length lies off the ridge faces; its start does not.)
TEST(Styles, LotusLeafStartsOnTheRidgeFaces) {
  Frame f = frame(1);
  ASSERT_GE(f.strokes[kLotus].size(), 10u);
  auto near_ridge = [&](const StrokePoint& p) {
    const int x = std::clamp(int(p.position.x), 0, 479), y = std::clamp(int(p.position.y), 0, 269);
    const int r = int(std::ceil(p.b)) + 2;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= 480 || yy >= 270) continue;
        const int32_t face = f.view.face.at(xx, yy);
        if (face >= 0 && sample().surface.ridge[face]) return true;
      }
    return false;
  };
  size_t on = 0;
  for (const Stroke& s : f.strokes[kLotus]) on += near_ridge(s.points.front());
  EXPECT_GE(double(on) / f.strokes[kLotus].size(), 0.9);
}

TEST(Styles, MiDotsLieLevel) {
  Frame f = frame(1);
  ASSERT_FALSE(f.strokes[kMiDot].empty());
  double sx = 0, sy = 0;  // mean direction, as a doubled angle (a dot has no sign)
  for (const Stroke& s : f.strokes[kMiDot]) {
    const V2f d = s.points.back().position - s.points.front().position;
    const double a = std::atan2(d.y, d.x);
    sx += std::cos(2 * a), sy += std::sin(2 * a);
  }
  const double angle = 0.5 * std::atan2(sy, sx) * 180 / M_PI;
  EXPECT_LT(std::abs(angle), 10.0);
}

TEST(Styles, RaindropsAreLargerNearTheCamera) {
  Frame f = frame(1, false);
  ASSERT_GT(f.strokes[kRaindrop].size(), 20u);
  // The nearest third of the raindrops against the farthest third, by the depth under them.
  std::vector<std::pair<float, float>> dots;  // depth, size
  for (const Stroke& s : f.strokes[kRaindrop]) {
    const V2f p = (s.points[0].position + s.points[1].position) * 0.5f;
    const float d = f.view.depth.at(std::clamp(int(p.x), 0, 479), std::clamp(int(p.y), 0, 269));
    if (std::isfinite(d)) dots.emplace_back(d, s.points[0].b);
  }
  std::sort(dots.begin(), dots.end());
  double near = 0, far = 0;
  int n_near = 0, n_far = 0;
  for (size_t i = 0; i < dots.size() / 3; ++i)
    near += dots[i].second, ++n_near, far += dots[dots.size() - 1 - i].second, ++n_far;
  ASSERT_GT(n_near, 0);
  ASSERT_GT(n_far, 0);
  EXPECT_GT(near / n_near, 1.05 * far / n_far);
}

TEST(Styles, BonelessToneFallsWithDistanceFromTheSilhouette) {
  Frame f = frame(1, false);
  ASSERT_FALSE(f.strokes[kBoneless].empty());
  // Along each wash stroke, points nearer a silhouette above them carry more ink: compare the
  // tone against the pixel's distance below the first terrain row of its column.
  std::vector<int> top(480, 270);
  for (int x = 0; x < 480; ++x)
    for (int y = 0; y < 270; ++y)
      if (f.view.face.at(x, y) >= 0) {
        top[x] = y;
        break;
      }
  double near = 0, far = 0;
  int n_near = 0, n_far = 0;
  for (const Stroke& s : f.strokes[kBoneless])
    for (const StrokePoint& p : s.points) {
      const int x = std::clamp(int(p.position.x), 0, 479);
      const double below = p.position.y - top[x];
      if (below < 10) near += p.ink, ++n_near;
      if (below > 60) far += p.ink, ++n_far;
    }
  ASSERT_GT(n_near, 0);
  ASSERT_GT(n_far, 0);
  EXPECT_GT(near / n_near, far / n_far);
}

// The light's range is stretched over the terrain in view: the twentieth of it most turned
// from the light is in full shade (the ambient alone), the most lit twentieth in full sun; with
// `light.stretch: false` the sample's low sun leaves its darkest rock lighter.
TEST(Light, StretchPutsTheFramesMostTurnedAwayRockInFullShade) {
  Sample& s = sample();
  ColourManager colour(find_ocio_config(""));
  auto percentiles = [&](bool stretch) {
    Scene scene = s.scene;
    scene.light.stretch = stretch;
    scene.fog.enabled = false;
    Shot shot(scene, s.terrain, s.styles, colour);
    const ViewCamera camera = shot.camera(1);
    ViewBuffers view = trace_view(s.terrain.mesh, camera);
    shade_view(view, camera, shot.shading(view, camera));
    std::vector<float> lum;
    for (size_t i = 0; i < view.depth.size(); ++i)
      if (std::isfinite(view.depth.data()[i])) lum.push_back(view.luminance.data()[i]);
    std::sort(lum.begin(), lum.end());
    return std::pair<double, double>{lum[lum.size() * 3 / 100], lum[lum.size() * 97 / 100]};
  };
  const auto [low, high] = percentiles(true);
  const auto [low_fixed, high_fixed] = percentiles(false);
  EXPECT_NEAR(low, s.scene.light.ambient, 0.01);
  EXPECT_NEAR(high, std::min(1.0, s.scene.light.ambient + s.scene.light.intensity), 0.01);
  EXPECT_GT(low_fixed, low + 0.05);
}

TEST(Styles, DarkerRockGetsMoreInkPerStroke) {
  Frame f = frame(1);
  for (int style : {kHemp, kLotus, kAxe, kRaindrop, kMiDot}) {
    double dark = 0, light = 0;
    int nd = 0, nl = 0;
    for (const Stroke& s : f.strokes[style]) {
      const StrokePoint& p = s.points[0];
      const int x = std::clamp(int(p.position.x), 0, 479),
                y = std::clamp(int(p.position.y), 0, 269);
      const float lum = f.view.luminance.at(x, y);
      if (lum < 0.5f) dark += p.ink, ++nd;
      if (lum > 0.7f) light += p.ink, ++nl;
    }
    if (nd == 0 || nl == 0) continue;
    EXPECT_GT(dark / nd, light / nl) << "style " << style;
  }
}

// Issue 15: every parameter a style declares changes what it paints (a parameter that does
// nothing is removed). Each number is moved well inside its range, each boolean flipped; the
// strokes must differ in count, place, width or ink. The mask (a file) is tested by its own test.
TEST(Styles, EveryDeclaredParameterChangesTheStrokes) {
  Sample& s = sample();
  // Painted as the scene's first style, 40 diffusion steps (the default max_steps: when the
  // wash lands depends on it).
  const ShadedView v(s, 1);
  // Heights of the terrain in view, for the region's limits.
  std::vector<float> heights;
  for (const V3f& p : s.terrain.mesh.positions) heights.push_back(p.y);
  std::sort(heights.begin(), heights.end());
  const double median_height = heights[heights.size() / 2];
  auto paint = [&](const StyleInfo& info, const ParamSet& params) { return v.paint(info, params); };
  auto same = [](const std::vector<Stroke>& a, const std::vector<Stroke>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i].id != b[i].id || a[i].points.size() != b[i].points.size() ||
          a[i].technique != b[i].technique || a[i].tension != b[i].tension ||
          a[i].brush.wetness != b[i].brush.wetness || a[i].brush.dry_out != b[i].brush.dry_out ||
          a[i].brush.k1 != b[i].brush.k1 || a[i].brush.tip != b[i].brush.tip ||
          a[i].start != b[i].start || a[i].at_once != b[i].at_once)
        return false;
      for (size_t k = 0; k < a[i].points.size(); ++k) {
        const StrokePoint &p = a[i].points[k], &q = b[i].points[k];
        if ((p.position - q.position).length() > 1e-4f || std::abs(p.b - q.b) > 1e-5f ||
            std::abs(p.a - q.a) > 1e-5f || std::abs(p.ink - q.ink) > 1e-5f ||
            std::abs(p.pressure - q.pressure) > 1e-5f)
          return false;
      }
    }
    return true;
  };
  for (const char* name :
       {"outline", "hemp_fiber", "lotus_leaf", "axe_cut", "raindrop", "mi_dot", "boneless"}) {
    const StyleInfo* info = s.styles.find(name);
    ASSERT_NE(info, nullptr) << name;
    const ParamSet defaults = info->defaults();
    const std::vector<Stroke> base = paint(*info, defaults);
    ASSERT_FALSE(base.empty()) << name;
    for (const ParamDecl& d : info->params) {
      ParamSet changed = defaults;
      if (d.type == ParamType::Float) {
        const double v = std::get<double>(d.default_value);
        double to = v != 0 ? v * (v * 1.6 <= d.max ? 1.6 : 0.5) : std::min(d.max, 0.5);
        if (d.name == "min_height") to = median_height;
        if (d.name == "max_height") to = median_height;
        if (d.name == "min_slope") to = 20;
        // Dots and chops are spaced in powers of two of the streamline's points (so a nearer
        // camera keeps every one and adds more between): only a change past 2x is sure to show
        // (closer: farther apart, the frame's few chops stay the same few).
        if (d.name == "spacing" || d.name == "dot_spacing") to = v * 0.3;
        if (d.name == "max_slope") to = 20;
        changed.set(d.name, to);
      } else if (d.type == ParamType::Int) {
        const int64_t v = std::get<int64_t>(d.default_value);
        changed.set(d.name, int64_t(v + 1 <= d.max ? v + 1 : v - 1));
      } else if (d.type == ParamType::Bool) {
        changed.set(d.name, !std::get<bool>(d.default_value));
      } else {
        continue;  // a path (the mask) or a colour: tested where they are used
      }
      // The sample's shot sees none of its mesh's borders (Silhouette.HiddenBordersAreCut
      // draws them).
      if (std::string(name) == "outline" && d.name == "borders") continue;
      if (d.name == "dark_detail" && same(base, paint(*info, changed))) {
        // Spacing is at 1080 lines: on this quarter-size frame lotus-leaf's finest spacing
        // already asks for the surface's finest level, so finer levels in shade add nothing
        // there. Four times the spacing is the picture a 1080-line frame has.
        ParamSet coarse = defaults;
        coarse.set("lod_spacing", 4 * defaults.real("lod_spacing"));
        changed.set("lod_spacing", 4 * defaults.real("lod_spacing"));
        EXPECT_FALSE(same(paint(*info, coarse), paint(*info, changed)))
            << name << "." << d.name << " does nothing";
        continue;
      }
      EXPECT_FALSE(same(base, paint(*info, changed))) << name << "." << d.name << " does nothing";
    }
  }
}

TEST(Styles, StrokesKeepTheirIdsAndParametersBetweenFrames) {
  // The sample's camera drifts about 6 m a frame. Issue 6: at least 95% of the stroke ids are
  // the same from one frame to the next (either way: few vanish, few appear).
  for (int first : {10, 200}) {
    Frame a = frame(first), b = frame(first + 1);
    for (int style : {kHemp, kLotus, kAxe, kRaindrop, kMiDot}) {
      std::set<uint64_t> ids_a, ids_b;
      for (const Stroke& s : a.strokes[style]) ids_a.insert(s.id);
      for (const Stroke& s : b.strokes[style]) ids_b.insert(s.id);
      // Enough strokes that 95% means something (axe-cut's chops are broad: fewer fit).
      ASSERT_GE(ids_a.size(), style == kAxe ? 20u : 30u) << "style " << style;
      size_t shared = 0;
      for (uint64_t id : ids_a) shared += ids_b.count(id);
      EXPECT_GE(100 * shared, 95 * ids_a.size()) << "style " << style << " frame " << first;
      EXPECT_GE(100 * shared, 95 * ids_b.size()) << "style " << style << " frame " << first;
      // The same stroke keeps its brush and technique, and its width: at each point of its own
      // length parameter seen in both frames, within 5% (widths follow the stroke's own depth,
      // not the frame's depth range).
      size_t compared = 0, steady = 0;
      for (const Stroke& s : a.strokes[style])
        for (const Stroke& t : b.strokes[style])
          if (s.id == t.id) {
            for (const StrokePoint& p : s.points)
              for (const StrokePoint& q : t.points)
                if (p.along >= 0 && p.along == q.along) {
                  ++compared;
                  steady += std::abs(q.b - p.b) <= 0.05f * std::max(p.b, q.b);
                }
            EXPECT_EQ(s.brush.wetness, t.brush.wetness);
            EXPECT_EQ(s.brush.bristles_per_radius, t.brush.bristles_per_radius);
            EXPECT_EQ(s.technique, t.technique);
            EXPECT_EQ(s.tension, t.tension);
            EXPECT_EQ(s.layer, t.layer);
            break;
          }
      EXPECT_GT(compared, 30u) << "style " << style;
      EXPECT_EQ(steady, compared) << "style " << style << " frame " << first;
    }
  }
}

}  // namespace
}  // namespace tsun
