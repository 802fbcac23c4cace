#include "tsun/style/texture_style.h"

#include <algorithm>

namespace tsun {

std::vector<ParamDecl> texture_params(double width, double lod_spacing, double tension) {
  std::vector<ParamDecl> d{
      ParamDecl::real("width", width, 0, 100, "stroke width in pixels at 1080 lines, nearest"),
      ParamDecl::real("far_width", 0.4, 0, 1, "width at the farthest terrain, as a fraction"),
      ParamDecl::real("dark_width", 0.5, 0, 10,
                      "strokes on black rock are this much wider (the brush pressed down in "
                      "shade; 1: twice as wide), none on white"),
      ParamDecl::real("ink", 0.9, 0, 1, "ink tone on black rock"),
      ParamDecl::real("light_ink", 0.3, 0, 1, "ink tone on white rock, as a fraction of ink"),
      ParamDecl::real("lit_density", 0.1, 0, 1,
                      "share of the strokes kept where the rock is lit (all where it is dark)"),
      ParamDecl::real("tension", tension, -1, 1, "Cardinal spline tension"),
      ParamDecl::real(
          "lod_spacing", lod_spacing, 1, 1000,
          "pixels between strokes on screen at 1080 lines (the level of detail, 7.3.3)"),
      ParamDecl::real("dark_detail", 1, 0, 4,
                      "finer levels of detail on black rock, none on white (each level up to "
                      "four times the strokes)"),
      ParamDecl::real("perturb", 1.5, 0, 100,
                      "control points move up to this many pixels (Fig 7.5)"),
      ParamDecl::integer("point_step", 2, 1, 100, "use every n-th streamline point"),
      ParamDecl::real("fog_limit", 0.5, 0, 1,
                      "no strokes where the fog takes this share of the tone; they thin out "
                      "from half of it"),
      ParamDecl::real("min_length", 6, 0, 1e6,
                      "strokes shorter than this (pixels at 1080 lines) are dropped"),
  };
  for (ParamDecl& r : region_params()) d.push_back(std::move(r));
  return d;
}

void set_default(std::vector<ParamDecl>& decls, const std::string& name, double value) {
  for (ParamDecl& d : decls)
    if (d.name == name) d.default_value = value;
}

void leave_out(std::vector<ParamDecl>& decls, const std::string& name) {
  std::erase_if(decls, [&](const ParamDecl& d) { return d.name == name; });
}

TextureParams texture_params_from(const ParamSet& p) {
  // A style may leave out what it has no use for: those take these values.
  auto real = [&](const char* name, double otherwise) {
    return p.has(name) ? p.real(name) : otherwise;
  };
  TextureParams t;
  t.width = p.real("width"), t.far_width = p.real("far_width"), t.ink = p.real("ink");
  t.light_ink = p.real("light_ink"), t.lit_density = p.real("lit_density");
  t.tension = real("tension", 0), t.lod_spacing = p.real("lod_spacing");
  t.dark_detail = p.real("dark_detail");
  t.perturb = p.real("perturb"), t.point_step = int(p.integer("point_step"));
  t.min_length = real("min_length", 0);
  t.min_gap = real("min_gap", 0);
  t.fog_limit = p.real("fog_limit");
  t.dark_width = p.real("dark_width");
  t.wetness = real("wetness", -1);
  t.region = region_from(p);
  return t;
}

namespace {

// The luminance a decision about a whole run is made from: at its streamline's seed, which moves
// smoothly with the camera, where the frame has shading; the run's mean otherwise.
double run_lightness(const FrameView& f, const ScreenRun& run) {
  return f.shading && f.surface ? seed_luminance(f, run.streamline) : run.luminance;
}

// How a stroke's width goes along its own length (StrokePoint::along, 0 to 1): the brush pressed
// down to full width over the first `press`, lifted from `lift` on to `end_width` of it at the
// end, so a long stroke starts blunt and ends in a point (width 1:3 and more).
struct PressLift {
  float start_width = 0.6f, press = 0.1f, lift = 0.55f, end_width = 0.3f;
  float at(float along) const {
    const float u = std::clamp(along, 0.0f, 1.0f);
    if (u < press) return start_width + (1 - start_width) * u / press;
    if (u > lift) return 1 + (end_width - 1) * (u - lift) / std::max(1e-6f, 1 - lift);
    return 1;
  }
};

}  // namespace

bool keep_run(const FrameView& f, const TextureParams& p, const ScreenRun& run) {
  const double lit = run_lightness(f, run);
  double keep = p.lit_density + (1 - p.lit_density) * (1 - lit);
  if (f.shading && f.surface) {
    // The seed's distance, not a pixel's, so the thinning moves smoothly with the camera.
    const V3d seed = to_d(streamline_seed(f.terrain.mesh, run.streamline));
    const double fog = fog_at(f, (seed - f.camera.position()).length());
    keep *= std::clamp(2 * (p.fog_limit - fog) / std::max(1e-9, p.fog_limit), 0.0, 1.0);
  }
  // Decided per streamline, so all its stretches agree.
  return random_uniform({f.seed, uint64_t(run.streamline), uint64_t(f.layer), 0x6b656570}) < keep;
}

double pressed(const FrameView& f, const TextureParams& p, const ScreenRun& run) {
  return 1 + p.dark_width * (1 - run_lightness(f, run));
}

Stroke run_stroke(const FrameView& f, const TextureParams& p, const ScreenRun& run,
                  Technique technique, const DepthRange& depths) {
  constexpr PressLift kShape;
  Stroke s;
  s.id = run.id;
  s.layer = f.layer;
  s.technique = technique;
  s.tension = float(p.tension);
  s.brush = f.brush;
  if (p.wetness >= 0) s.brush.wetness = float(p.wetness);
  const double scale = width_scale(f);
  // The brush presses down in shade: the streamline's darkness widens the whole stroke alike.
  const double press = pressed(f, p, run);
  for (size_t i = 0; i < run.points.size(); ++i) {
    const float ink = mark_ink(f, p, run.luminance, run.depth[i]);
    // Fig 7.5: the control points wander a little, the same way on every frame.
    // A bundle's strokes wander each their own way.
    const uint64_t at = run.index[i] | (uint64_t(run.companion) << 32);
    const double dx =
        (random_uniform({f.seed, run.streamline, at, 1}) - 0.5) * 2 * p.perturb * scale;
    const double dy =
        (random_uniform({f.seed, run.streamline, at, 2}) - 0.5) * 2 * p.perturb * scale;
    const float along = run.along(i);
    const float b =
        float(0.5 * depth_width(depths, run.depth[i], p.width * scale * press, p.far_width)) *
        kShape.at(along);
    StrokePoint point{run.points[i] + V2f(float(dx), float(dy)), b * 0.6f, b, 1, ink};
    point.along = along;
    s.points.push_back(point);
  }
  return s;
}

float mark_ink(const FrameView& f, const TextureParams& p, float luminance, double depth) {
  return float(tone(float(p.ink), luminance, float(p.light_ink)) * (1 - fog_at(f, depth)));
}

RunOptions run_options(const TextureParams& p) {
  RunOptions o;
  o.lod_spacing = p.lod_spacing, o.point_step = p.point_step, o.min_length = p.min_length;
  o.dark_levels = p.dark_detail;
  return o;
}

std::vector<Stroke> strokes_along_runs(const FrameView& f, const TextureParams& p,
                                       const RunOptions& options, Technique technique) {
  const DepthRange depths = depth_range(f.terrain);
  RunOptions o = options;
  o.min_gap = p.min_gap;
  std::vector<Stroke> out;
  for (const ScreenRun& run : visible_runs(f, p.region, o))
    if (keep_run(f, p, run)) out.push_back(run_stroke(f, p, run, technique, depths));
  return out;
}

std::vector<DotSite> dot_sites(const FrameView& f, const TextureParams& p,
                               const std::vector<ScreenRun>& runs, double spacing_pixels) {
  std::vector<DotSite> out;
  const double spacing = spacing_pixels * width_scale(f);
  const uint32_t first = uint32_t(std::max(1, p.point_step));
  for (const ScreenRun& run : runs) {
    if (!keep_run(f, p, run)) continue;
    const size_t n = run.points.size();
    for (size_t i = 0; i < n; ++i) {
      // Pixels per streamline point here, from the neighbouring run point.
      const size_t j = i + 1 < n ? i + 1 : i, k = i + 1 < n ? i : (i > 0 ? i - 1 : i);
      const double pixels = (run.points[j] - run.points[k]).length();
      const double per_point = pixels / std::max(1.0, double(run.index[j]) - run.index[k]);
      // Every m-th streamline point, m the smallest power-of-two multiple of point_step that
      // puts dots `spacing` apart. Halving m as the camera comes closer keeps every dot there
      // was and adds one between each pair.
      uint32_t m = first;
      while (m < (1u << 20) && double(m) * per_point < spacing) m *= 2;
      if (run.index[i] % m == 0)
        out.push_back(
            {&run, i,
             companion_id((uint64_t(run.streamline) << 20) + run.index[i], run.companion)});
    }
  }
  return out;
}

Stroke dot_stroke(const FrameView& f, uint64_t id, double wetness) {
  Stroke s;
  s.id = id;
  s.layer = f.layer;
  s.brush = f.brush;
  s.brush.wetness = float(wetness);
  return s;
}

}  // namespace tsun
