#include "tsun/render/frame.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tsun/brush/hairy_brush.h"
#include "tsun/core/hash.h"
#include "tsun/core/math.h"
#include "tsun/output/exr_writer.h"
#include "tsun/render/ink.h"
#include "tsun/render/mist.h"
#include "tsun/view/shadow_cache.h"
#include "tsun/view/surface_layers.h"

namespace tsun {
namespace {

class StageTimer {
 public:
  StageTimer(FrameStats& stats, const StageCallback& cb, int total)
      : stats_(stats), cb_(cb), total_(total), last_(std::chrono::steady_clock::now()) {}
  void done(const std::string& stage) {
    aside(stage);
    if (cb_) cb_(double(++count_) / total_);
  }
  // The time since the last stage, kept under its own name and not counted as a stage done.
  void aside(const std::string& name) {
    auto now = std::chrono::steady_clock::now();
    stats_.seconds.emplace_back(name, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }
  // One stage made of parts timed by whoever ran it.
  void done(const std::vector<std::pair<std::string, double>>& parts) {
    for (const auto& part : parts) stats_.seconds.push_back(part);
    last_ = std::chrono::steady_clock::now();
    if (cb_) cb_(double(++count_) / total_);
  }

 private:
  FrameStats& stats_;
  const StageCallback& cb_;
  int total_, count_ = 0;
  std::chrono::steady_clock::time_point last_;
};

// Low, from the upper left of the picture and a little behind the mountains: the faces turned
// to the viewer are half in shade, the left flanks lit.
V3d painters_light(const CameraPose& pose) {
  V3d forward = pose.look_at - pose.position;
  forward.y = 0;
  forward = forward.length() > 0 ? forward.normalized() : V3d(0, 0, -1);
  const V3d up(0, 1, 0), right = forward.cross(up).normalized();
  return (right * -0.75 + forward * 0.35 + up * 0.55).normalized();
}

// The k-th smallest of v (v's order changes): what v[k] is once v is sorted, without the sort.
template <typename T>
T quantile(std::vector<T>& v, size_t k) {
  std::nth_element(v.begin(), v.begin() + ptrdiff_t(k), v.end());
  return v[k];
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const size_t k = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + ptrdiff_t(k), v.end());
  if (v.size() % 2) return v[k];
  return (v[k] + *std::max_element(v.begin(), v.begin() + ptrdiff_t(k))) / 2;
}

}  // namespace

StrokeSizes stroke_sizes(const std::vector<Stroke>& strokes) {
  StrokeSizes out;
  out.strokes = int(strokes.size());
  std::vector<double> lengths, widths, b;
  for (const Stroke& s : strokes) {
    double length = 0;
    b.clear();
    for (size_t i = 0; i < s.points.size(); ++i) {
      if (i) length += double((s.points[i].position - s.points[i - 1].position).length());
      b.push_back(s.points[i].b);
    }
    lengths.push_back(length);
    if (!b.empty()) widths.push_back(2 * median(b));
  }
  out.median_length = median(lengths);
  out.median_width = median(widths);
  return out;
}

Shot::Shot(const Scene& scene, const Terrain& terrain, const StyleRegistry& registry,
           const ColourManager& colour, const ShotCache* shot_cache)
    : scene_(scene), terrain_(terrain), colour_(colour) {
  for (const StyleInstance& inst : scene.styles) {
    const StyleInfo* info = registry.find(inst.style);
    if (!info) throw InputError(inst.where, fmt::format("unknown style '{}'", inst.style));
    styles_.push_back({info, info->create(inst.params), brush_params_from(inst.brush)});
  }
  const Box3f& b = terrain.mesh.bounds;
  double diagonal = (to_d(b.max) - to_d(b.min)).length();
  shading_.light_direction = scene.light.direction
                                 ? *scene.light.direction
                                 : painters_light(camera_pose(scene.render.frames.front()));
  shading_.intensity = scene.light.intensity;
  shading_.ambient = scene.light.ambient;
  shading_.fog = scene.fog.enabled;
  shading_.fog_start = scene.fog.start;
  if (scene.fog.half_distance) shading_.fog_half_distance = *scene.fog.half_distance;
  // The shadow map and the paper sheet side by side, each made or read from the shot's cache
  // (neither reads the other).
  tbb::parallel_invoke(
      [&] {
        if (!scene.light.shadows) return;
        if (shot_cache)
          shading_.shadow = cached_shadow_map(terrain.mesh, shading_.light_direction,
                                              kShadowMapSize, shot_cache->folder, shot_cache->log);
        else
          shading_.shadow =
              std::make_shared<ShadowMap>(terrain.mesh, shading_.light_direction, kShadowMapSize);
      },
      [&] {
        sheet_ = make_sheet(scene.paper, scene.render.width, scene.render.height,
                            picture_scale(scene.render.height), shot_cache);
      });
  near_clip_ = std::max(1e-6, diagonal * 1e-5);
  shading_.fog_luminance = scene.fog.luminance;
  paper_rgb_ = colour.picked_to_working(scene.paper.params().color);
  ink_rgb_ = colour.picked_to_working(scene.brush.ink_color);
  scene_hash_ = ContentHash().add(scene.canonical_text).hex();
}

void Shot::set_surface(const SurfaceAnalysis* surface) {
  std::promise<const SurfaceAnalysis*> made;
  made.set_value(surface);
  surface_ = made.get_future().share();
}

bool Shot::needs_surface(const Scene& scene, const StyleRegistry& styles) {
  for (const StyleInstance& inst : scene.styles)
    if (const StyleInfo* info = styles.find(inst.style); info && info->needs_surface) return true;
  return !scene.render.debug_layers.empty();
}

CameraPose Shot::camera_pose(int frame) const {
  if (!scene_.camera.track.samples.empty()) {
    const CameraSample* c = scene_.camera.track.at(frame);
    if (!c)  // the render checks the range first; this is for callers that did not
      throw InputError(scene_.camera.file_where, fmt::format("the camera file {} has no frame {}",
                                                             scene_.camera.track.file, frame));
    return {c->position, c->position + c->forward, c->fov, c->up};
  }
  if (!scene_.camera.keys.empty()) return interpolate_camera(scene_.camera.keys, frame);
  return default_camera(terrain_.mesh, double(scene_.render.width) / scene_.render.height);
}

ViewCamera Shot::camera(int frame) const {
  return ViewCamera(camera_pose(frame), scene_.render.width, scene_.render.height, near_clip_);
}

Shading Shot::shading(const ViewBuffers& view, const ViewCamera& camera) const {
  Shading s = shading_;
  // One pixel in seven is plenty for quantiles, and they move smoothly as the camera does
  // (the nearest or the most lit pixel alone would jump).
  constexpr size_t kSampleStep = 7;
  if (scene_.light.stretch) {
    // A painter's range of values whatever the terrain's relief: the faces turned most from
    // the light in view (the darkest twentieth) are in full shade, the most lit twentieth in
    // full sun. Low relief seen under a low sun is otherwise grey all over. The samples are lit
    // in parallel (each with its shadow lookup), and only the two quantiles are picked.
    const size_t samples = (view.depth.size() + kSampleStep - 1) / kSampleStep;
    std::vector<double> direct(samples, NAN);  // NaN: the sample sees no terrain
    const V3d eye = camera.position();
    tbb::parallel_for(tbb::blocked_range<size_t>(0, samples, 4096), [&](const auto& range) {
      for (size_t k = range.begin(); k != range.end(); ++k) {
        const size_t i = k * kSampleStep;
        const float d = view.depth.data()[i];
        if (!std::isfinite(d)) continue;
        const int x = int(i % size_t(view.depth.width())), y = int(i / size_t(view.depth.width()));
        const V3d p = eye + camera.ray_direction(x + 0.5, y + 0.5) * double(d);
        direct[k] = direct_light(s, p, to_d(view.normal.data()[i]));
      }
    });
    direct.erase(
        std::remove_if(direct.begin(), direct.end(), [](double v) { return std::isnan(v); }),
        direct.end());
    if (direct.size() >= 16) {
      const double low = quantile(direct, direct.size() / 20),
                   high = quantile(direct, direct.size() * 19 / 20);
      if (high - low > 0.05) s.direct_low = low, s.direct_high = high;
    }
  }
  if (!s.fog || scene_.fog.half_distance) return s;
  // Three planes, whatever the vantage: the nearer half of the terrain in view clear (from a
  // low eye its nearest third is the ground at one's feet; the mountain that is the subject
  // lies beyond), the mist taking two thirds of the tone at the farthest tenth. Quantiles, not
  // the nearest and farthest pixel, so the mist moves smoothly as the camera does.
  std::vector<float> depths;
  for (size_t i = 0; i < view.depth.size(); i += kSampleStep)
    if (std::isfinite(view.depth.data()[i])) depths.push_back(view.depth.data()[i]);
  if (depths.size() < 16) return s;
  const double near = quantile(depths, depths.size() / 2),
               far = quantile(depths, depths.size() * 9 / 10);
  s.fog_start = std::max(scene_.fog.start, near);
  s.fog_half_distance = std::max(1e-6, (far - s.fog_start) / 1.585);  // 1 - 2^-1.585 = 2/3
  return s;
}

std::vector<std::vector<Stroke>> style_strokes(const Shot& shot, const ViewCamera& camera,
                                               const ViewBuffers& view, const Shading& shading,
                                               const SurfaceAnalysis* surface, int frame) {
  const Scene& scene = shot.scene();
  const DiffusionSettings diffusion = scene.paper.diffusion_settings();
  const uint32_t style_delay = uint32_t(diffusion.style_delay);
  // The styles side by side: each reads only the frame's views (see Style::strokes).
  std::vector<std::vector<Stroke>> by_style(shot.styles().size());
  tbb::parallel_for(size_t(0), by_style.size(), [&](size_t i) {
    FrameView fv{shot.terrain(),         camera,  view,    scene.seed, frame, int(i),
                 shot.styles()[i].brush, surface, &shading};
    const uint32_t delay = style_delay * uint32_t(i);
    if (diffusion.enabled) fv.diffusion_steps = std::max(0, diffusion.max_steps - int(delay));
    by_style[i] = shot.styles()[i].style->strokes(fv);
    for (Stroke& st : by_style[i]) st.start += delay;
  });
  return by_style;
}

RenderedFrame render_frame(const Shot& shot, int frame, FrameStats& stats,
                           const StageCallback& on_stage, PlanesAhead* ahead) {
  const Scene& scene = shot.scene();
  const int W = scene.render.width, H = scene.render.height;
  stats.frame = frame;
  StageTimer timer(stats, on_stage, 4);

  const ViewCamera camera = shot.camera(frame);
  ViewBuffers view = trace_view(shot.terrain().mesh, camera);
  const Shading shading = shot.shading(view, camera);
  shade_view(view, camera, shading);
  timer.done("view");

  std::vector<std::string> layers;
  for (const ShotStyle& s : shot.styles()) layers.push_back(s.info->layer);
  std::vector<Stroke> strokes;
  // On the first frame the analysis may still be on its way from its cache (main.cpp): the
  // view above did not need it, the strokes wait here, and the wait is not the strokes' time.
  const SurfaceAnalysis* surface = shot.surface();
  if (surface) timer.aside("surface_wait");
  std::vector<std::vector<Stroke>> by_style =
      style_strokes(shot, camera, view, shading, surface, frame);
  for (size_t i = 0; i < shot.styles().size(); ++i) {
    std::vector<Stroke>& s = by_style[i];
    stats.strokes[shot.styles()[i].info->name] = int(s.size());
    stats.stroke_sizes[shot.styles()[i].info->name] = stroke_sizes(s);
    for (Stroke& st : s) strokes.push_back(std::move(st));
  }
  timer.done("strokes");

  const std::vector<std::string>& matte_types = scene.output.cryptomatte;
  const bool stroke_mattes =
      std::find(matte_types.begin(), matte_types.end(), "stroke") != matte_types.end();
  InkResult ink = lay_ink(strokes, scene.seed, layers, W, H, scene.paper, shot.sheet(),
                          stroke_mattes, float(picture_scale(H)), ahead);
  stats.bristle_deposits = ink.brush.bristle_deposits;
  stats.diffusion = ink.diffusion;
  timer.done({{"brush", ink.brush_seconds}, {"diffusion", ink.diffusion_seconds}});
  Canvas& canvas = ink.canvas;
  apply_mist(scene.mist, view, camera, canvas);

  RenderedFrame out{std::move(view),
                    compose(std::move(canvas), shot.paper_rgb(), shot.ink_rgb()),
                    {},
                    {},
                    {},
                    {}};
  std::vector<std::string> regions;
  for (const StyleInstance& st : scene.styles) regions.push_back(st.region);
  out.mattes = frame_mattes(matte_types, out.painting.canvas, out.painting.ink, strokes,
                            stroke_mattes ? &ink.shares : nullptr, regions);
  for (size_t i = 0; i < layers.size(); ++i) {
    double sum = 0;
    const Grid<float>& l = out.painting.canvas.layer(int(i));
    for (size_t p = 0; p < l.size(); ++p) sum += l.data()[p];
    stats.coverage[layers[i]] = sum / double(l.size());
  }
  for (const std::string& layer : scene.render.debug_layers) {
    if (!shot.surface()) break;
    if (layer == "streamline")
      out.debug.emplace_back(
          "streamline.Y", draw_streamlines(*shot.surface(), shot.terrain().mesh, camera, out.view));
    if (layer == "ridge") out.debug.emplace_back("ridge.Y", ridge_map(*shot.surface(), out.view));
  }
  out.world_to_camera = camera.camera_from_world();
  out.world_to_ndc = camera.camera_from_world() * camera.ndc_from_camera();
  timer.done("compose");
  return out;
}

void write_frame(const Shot& shot, const RenderedFrame& f, int frame, const std::string& path,
                 const std::string& preview_path) {
  ExrHeader h;
  h.colour_space = shot.colour().working_space();
  h.paper_rgb = shot.paper_rgb();
  h.ink_rgb = shot.ink_rgb();
  h.chromaticities = shot.colour().chromaticities();
  h.world_to_camera = f.world_to_camera;
  h.world_to_ndc = f.world_to_ndc;
  h.frame = frame;
  h.scene_hash = shot.scene_hash();
  h.scene_file = shot.scene().file;
  h.compression = shot.scene().output.compression;
  std::vector<ExrChannel> extra{{"luminance.Y", f.view.luminance.data()},
                                {"depth.Z", f.view.depth.data()}};
  for (const auto& [name, grid] : f.debug) extra.push_back({name, grid.data()});
  std::vector<ExrChannelGroup> groups;
  for (const MatteImage& m : f.mattes) {
    groups.push_back({m.channel_names(), [&m](int y0, int y1, float* out, size_t stride) {
                        m.fill(y0, y1, out, stride);
                      }});
    const std::string key = "cryptomatte/" + m.key() + "/";
    h.string_attributes.emplace_back(key + "name", m.type_name());
    h.string_attributes.emplace_back(key + "hash", "MurmurHash3_32");
    h.string_attributes.emplace_back(key + "conversion", "uint32_to_float32");
    h.string_attributes.emplace_back(key + "manifest", m.manifest());
  }
  write_painting(f.painting, extra, h, path, preview_path, shot.colour(), groups);
}

}  // namespace tsun
