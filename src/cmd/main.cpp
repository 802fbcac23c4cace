// The tsun command. Exit status: 0 success, 2 bad input or usage (nothing written), 1 any
// other failure. Errors: one line on stderr, "tsun: error: FILE:LINE:COL: what is wrong".
#include <fmt/format.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "drop.h"
#include "output_paths.h"
#include "paint2d.h"
#include "progress.h"
#include "stats_json.h"
#include "stroke.h"
#include "tsun/brush/brush_params.h"
#include "tsun/core/huge_pages.h"
#include "tsun/core/image_io.h"
#include "tsun/output/atomic_file.h"
#include "tsun/output/colour.h"
#include "tsun/output/zip_deflate.h"
#include "tsun/paper/paper_cache.h"
#include "tsun/paper/paper_params.h"
#include "tsun/render/frame.h"
#include "tsun/scene/frames.h"
#include "tsun/style/plugin.h"
#include "tsun/style/registry.h"
#include "tsun/surface/analysis.h"
#include "tsun/surface/surface_cache.h"
#include "tsun/terrain/registry.h"
#include "tsun/terrain/terrain_cache.h"
#include "tsun/version.h"

namespace fs = std::filesystem;

namespace tsun {
namespace {

struct RenderOptions {
  std::string scene;
  std::string frames;
  std::string output;
  std::string preview;
  bool skip_existing = false;
  std::string progress = "auto";
  std::string stats;
  std::string ocio;
  std::string cache;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_paths;
};

Log make_log();

// The compiled-in styles and those of the plugins on the path.
StyleRegistry all_styles(const std::vector<std::string>& plugin_paths) {
  StyleRegistry styles = builtin_styles();
  load_style_plugins(plugin_folders(plugin_paths), styles, make_log());
  return styles;
}

Log make_log() {
  return Log([](Log::Level level, const std::string& m) {
    if (level == Log::Level::Warning)
      fmt::print(stderr, "tsun: warning: {}\n", m);
    else
      fmt::print(stderr, "tsun: {}\n", m);
  });
}

double peak_memory_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

std::vector<Override> overrides_of(const RenderOptions& o) {
  std::vector<Override> overrides;
  for (const std::string& s : o.sets) overrides.push_back(parse_override(s));
  return overrides;
}

// The shot cache's folder, or none (said on the log) when there is no usable one: the paper
// sheet and shadow map are then made by this process, which costs time, not the frame.
std::string shot_cache_folder_or_none(const std::string& surface_cache_file, const Log& log) {
  try {
    return shot_cache_folder(surface_cache_file);
  } catch (const Failure& e) {
    log.warning(
        fmt::format("{}; the paper sheet and shadow map are made for this process only", e.what()));
    return {};
  }
}

int run_render(const RenderOptions& o) {
  const double before_main = seconds_since_process_start();
  SetupTimer setup;
  const Log log = make_log();
  const StyleRegistry styles = all_styles(o.plugin_paths);
  const TerrainReaderRegistry readers = builtin_terrain_readers();
  const Scene scene = load_scene(o.scene, overrides_of(o), styles, readers);

  std::vector<int> frames = scene.render.frames;
  if (!o.frames.empty()) {
    try {
      frames = parse_frames(o.frames);
    } catch (const InputError& e) {
      throw InputError(fmt::format("-f: {}", e.what()));
    }
  }
  if (!scene.camera.track.samples.empty())
    if (const std::string missing = missing_frames(scene.camera.track, frames); !missing.empty())
      throw InputError(
          scene.camera.file_where,
          fmt::format("the camera file {} covers frames {}-{}; the render asks "
                      "for frames it does not have: {}",
                      scene.camera.track.file, scene.camera.track.samples.front().frame,
                      scene.camera.track.samples.back().frame, missing));
  std::string pattern = !o.output.empty()            ? o.output
                        : !scene.output.path.empty() ? scene.output.path
                                                     : scene.name + ".####.exr";
  std::string preview = !o.preview.empty() ? o.preview : scene.output.preview;
  for (const std::string* p : {&pattern, &preview}) {
    if (p->empty()) continue;
    if (frames.size() > 1 && !has_frame_token(*p))
      throw InputError(
          fmt::format("'{}' has no frame token (#### or $F4) but {} frames are asked for; "
                      "each would overwrite the last",
                      *p, frames.size()));
    check_folder(*p, p == &pattern ? "output" : "preview");
  }
  if (!o.stats.empty()) check_folder(o.stats, "stats");
  if (fs::path(pattern).extension() != ".exr")
    throw InputError(fmt::format("output '{}' must end in .exr", pattern));
  // Never overwrite what the user gave us: frames, previews, stats and the cache are checked
  // against every file the scene read (the default cache path once the terrain gives its key).
  const std::string ocio = find_ocio_config(o.ocio);
  std::vector<std::string> inputs = scene_inputs(scene);
  inputs.push_back(ocio);
  for (int f : frames) {
    refuse_to_overwrite(expand_frame_pattern(pattern, f), inputs);
    if (!preview.empty()) refuse_to_overwrite(expand_frame_pattern(preview, f), inputs);
  }
  refuse_to_overwrite(o.stats, inputs);
  if (!o.cache.empty()) {
    check_folder(o.cache, "cache");
    refuse_to_overwrite(o.cache, inputs);
  }

  // The first frame's diffusion planes, made while the set-up below keeps one core busy
  // (PlanesAhead): on this kind of machine a fresh page costs more than the work on it.
  std::optional<PlanesAhead> planes_ahead;
  if (scene.paper.diffusion_settings().enabled && tbb::this_task_arena::max_concurrency() > 1)
    planes_ahead.emplace(scene.render.width, scene.render.height,
                         planes_diffused(int(scene.styles.size())));
  const ColourManager colour(ocio);
  Progress progress(Progress::parse(o.progress, isatty(STDOUT_FILENO)));
  setup.done("scene");
  // The shot's cache: the meshed terrain, the paper sheet and the shadow map.
  std::optional<ShotCache> shot_cache;
  if (std::string folder = shot_cache_folder_or_none(o.cache, log); !folder.empty())
    shot_cache = ShotCache{std::move(folder), log};
  const Terrain terrain =
      cached_terrain(readers, scene.terrain, shot_cache ? shot_cache->folder : "", log);
  setup.done("terrain");
  // The progress only rises (a frame's write finishes while the next one renders; a first
  // render's surface analysis reports from its own thread).
  std::mutex reached_mutex;
  double reached = -1;
  auto advance = [&](double fraction, const std::string& label) {
    const std::lock_guard<std::mutex> lock(reached_mutex);
    if (fraction <= reached) return;
    reached = fraction;
    progress.update(fraction, label);
  };
  // Frame i's share `done` of its stages, as a share of the whole job (the last tenth of a
  // frame is its write, which finishes later).
  auto frame_fraction = [&](size_t i, double done) {
    return (double(i) + done * 0.9) / double(std::max<size_t>(frames.size(), 1));
  };
  // Made afresh, the analysis is what the first frame's strokes wait for: its progress goes
  // between that frame's view (a quarter of its stages) and its strokes (a half).
  const std::string analysis_label =
      frames.empty() ? ""
                     : fmt::format("frame {} (1/{}): surface analysis", frames[0], frames.size());
  auto analysis_progress = [&](double done) {
    advance(frame_fraction(0, 0.25 + 0.24 * done), analysis_label);
  };
  // The surface analysis (from its cache) is read beside the shot and the first frame's view,
  // which do not read it; a frame's strokes wait for it (Shot::surface). With one thread it is
  // read when first asked for. The stats give it its own time. Its cache is checked here, so a
  // refusal is said before any work.
  SurfaceAnalysis surface;
  double shot_seconds = 0, surface_seconds = 0;
  auto seconds_since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  std::optional<Shot> made_shot;
  std::shared_future<const SurfaceAnalysis*> surface_read;
  if (Shot::needs_surface(scene, styles)) {
    const SurfaceParams sp = surface_params_from(scene.surface);
    std::string cache = surface_cache_path(o.cache, surface_cache_key(terrain.mesh, sp));
    refuse_to_overwrite(cache, inputs);
    const auto policy =
        tbb::this_task_arena::max_concurrency() > 1 ? std::launch::async : std::launch::deferred;
    surface_read = std::async(policy, [&, sp, cache = std::move(cache)] {
                     const auto t0 = std::chrono::steady_clock::now();
                     surface =
                         cached_surface_analysis(terrain.mesh, sp, cache, log, analysis_progress);
                     surface_seconds = seconds_since(t0);
                     return static_cast<const SurfaceAnalysis*>(&surface);
                   }).share();
  }
  {
    const auto t0 = std::chrono::steady_clock::now();
    made_shot.emplace(scene, terrain, styles, colour, shot_cache ? &*shot_cache : nullptr);
    shot_seconds = seconds_since(t0);
  }
  Shot& shot = *made_shot;
  if (surface_read.valid()) shot.set_surface(surface_read);
  setup.done({{"shot", shot_seconds}});
  // OpenImageIO loads beside the frames, which need it only to write. Not before: while the
  // loader binds its libraries no thread can be started, and the set-up above starts two (the
  // diffusion's planes, the surface's read).
  start_loading_image_io();

  nlohmann::json stats;
  stats["tsun_version"] = TSUN_VERSION;
  stats["exr_zip_deflater"] = exr_zip_deflater();
  stats["scene"] = scene.file;
  stats["scene_hash"] = shot.scene_hash();
  stats["terrain"] = terrain_json(terrain);
  stats["terrain"]["source"] = scene.terrain.source;
  stats["frames"] = nlohmann::json::array();
  // A frame's EXR and preview are written while the next frame renders, when more than one
  // thread is allowed: the write is about a sixth of a 1080p frame's time, most of it zip
  // compression. Lines and stats stay in frame order; a failed write fails the render.
  const bool overlap_writes = tbb::this_task_arena::max_concurrency() > 1;
  struct PendingWrite {
    std::future<double> seconds;
    nlohmann::json stats;
    std::string path, preview, label;
    double done;
  };
  std::optional<PendingWrite> pending;
  auto finish_write = [&] {
    if (!pending) return;
    PendingWrite w = std::move(*pending);
    pending.reset();
    const double seconds = w.seconds.get();  // rethrows the write's error
    w.stats["seconds"]["write"] = seconds;
    w.stats["seconds"]["total"] = w.stats["seconds"]["total"].get<double>() + seconds;
    advance(w.done, w.label);
    progress.line(fmt::format("wrote {}", w.path));
    if (!w.preview.empty()) progress.line(fmt::format("wrote {}", w.preview));
    stats["frames"].push_back(std::move(w.stats));
  };
  for (size_t i = 0; i < frames.size(); ++i) {
    const int frame = frames[i];
    const std::string path = expand_frame_pattern(pattern, frame);
    const std::string preview_path = preview.empty() ? "" : expand_frame_pattern(preview, frame);
    std::string label = fmt::format("frame {} ({}/{})", frame, i + 1, frames.size());
    // A frame is done when its EXR and its preview both landed (a kill between the two left
    // the EXR alone, and the frame was never finished).
    if (o.skip_existing && image_io().complete_exr(path) &&
        (preview_path.empty() || image_io().complete_preview(preview_path))) {
      finish_write();
      progress.line(fmt::format("skipped {} (exists)", path));
      advance(double(i + 1) / frames.size(), label);
      continue;
    }
    FrameStats fs;
    auto image = std::make_shared<RenderedFrame>(render_frame(
        shot, frame, fs, [&](double done) { advance(frame_fraction(i, done), label); },
        planes_ahead ? &*planes_ahead : nullptr));
    finish_write();
    nlohmann::json fj;
    fj["frame"] = frame;
    fj["output"] = path;
    if (!preview_path.empty()) fj["preview"] = preview_path;
    double total = 0;
    for (auto& [stage, sec] : fs.seconds) fj["seconds"][stage] = sec, total += sec;
    fj["seconds"]["total"] = total;
    fj["strokes"] = fs.strokes;
    for (const auto& [style, sizes] : fs.stroke_sizes) {
      auto px = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
      fj["styles"][style] = {{"strokes", sizes.strokes},
                             {"median_length_px", px(sizes.median_length)},
                             {"median_width_px", px(sizes.median_width)}};
    }
    fj["coverage"] = fs.coverage;
    fj["diffusion_steps"] = fs.diffusion.steps;
    fj["diffusion"] = diffusion_json(fs.diffusion);
    fj["bristle_deposits"] = fs.bristle_deposits;
    fj["peak_memory_mb"] = peak_memory_mb();
    auto write = [&shot, image, frame, path, preview_path] {
      const auto tw = std::chrono::steady_clock::now();
      write_frame(shot, *image, frame, path, preview_path);
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count();
    };
    pending = PendingWrite{
        std::async(overlap_writes ? std::launch::async : std::launch::deferred, std::move(write)),
        std::move(fj),
        path,
        preview_path,
        label,
        double(i + 1) / frames.size()};
    if (!overlap_writes) finish_write();
  }
  finish_write();
  progress.finish();
  if (!o.stats.empty()) {
    // Where a one-frame farm task spends its time outside the frames: before main (the
    // dynamic loader), reading the scene, the terrain, the shot's shadow map and paper sheet,
    // the surface analysis or its cache. `process` runs from process start to here.
    stats["setup_seconds"] = setup.seconds();
    stats["setup_seconds"]["before_main"] = before_main;
    // Read beside the first frame; 0 when no frame asked for it (all skipped, one thread).
    const bool surface_done =
        surface_read.valid() &&
        surface_read.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    stats["setup_seconds"]["surface"] = surface_done ? surface_seconds : 0.0;
    // OpenImageIO's load ran beside the frames (on a core they could have used, on a machine
    // with few); the frames waited for it only where `image_library_wait` says.
    const ImageIoTimes image_library = image_io_times();
    stats["setup_seconds"]["image_library"] = image_library.load_seconds;
    stats["setup_seconds"]["image_library_wait"] = image_library.waited_seconds;
    stats["process_seconds"] = seconds_since_process_start();
    write_stats(o.stats, stats);
  }
  return 0;
}

// The style reference of docs/styles.md, from the same declarations the scene reader checks.
void print_style_markdown(const StyleRegistry& styles) {
  for (const StyleInfo& s : styles.styles()) {
    fmt::print("### `{}` (layer `{}.Y`)\n\n{}\n\n", s.name, s.layer, s.summary);
    fmt::print("{}\n", params_markdown_table(s.params));
  }
}

// For tools (the Blender add-on): the styles with their parameters, and the paper and brush
// presets, as JSON.
void print_styles_json(const StyleRegistry& styles) {
  nlohmann::json j;
  j["tsun_version"] = TSUN_VERSION;
  j["styles"] = nlohmann::json::array();
  for (const StyleInfo& s : styles.styles()) {
    nlohmann::json style{{"name", s.name}, {"layer", s.layer}, {"summary", s.summary}};
    style["params"] = nlohmann::json::array();
    for (const ParamDecl& p : s.params) {
      nlohmann::json d{{"name", p.name}, {"type", to_string(p.type)}, {"doc", p.doc}};
      std::visit([&](const auto& v) { d["default"] = v; }, p.default_value);
      if (p.type == ParamType::Float || p.type == ParamType::Int)
        d["min"] = p.min, d["max"] = p.max;
      if (p.type == ParamType::Choice) d["choices"] = p.choices;
      style["params"].push_back(d);
    }
    j["styles"].push_back(style);
  }
  for (const auto& [key, kind] :
       {std::pair{"papers", paper_presets()}, std::pair{"brushes", brush_presets()}}) {
    j[key] = nlohmann::json::array();
    for (const Preset& p : shipped_presets(kind))
      j[key].push_back({{"name", p.name}, {"summary", p.summary}});
  }
  fmt::print("{}\n", j.dump(1));
}

int run_styles(const std::string& name, const std::vector<std::string>& plugin_paths, bool markdown,
               bool json) {
  const StyleRegistry styles = all_styles(plugin_paths);
  if (json) {
    print_styles_json(styles);
    return 0;
  }
  if (markdown) {
    print_style_markdown(styles);
    return 0;
  }
  for (const StyleInfo& s : styles.styles()) {
    if (!name.empty() && s.name != name) continue;
    fmt::print("{}  (layer {}.Y)\n  {}\n", s.name, s.layer, s.summary);
    for (const ParamDecl& p : s.params) {
      fmt::print("  {:<22} {:<6} {:<8} {:<14} {}\n", p.name, to_string(p.type),
                 to_string(p.default_value), range_of(p), p.doc);
    }
  }
  if (!name.empty() && !styles.find(name))
    throw InputError(
        fmt::format("no style named '{}' (registered: {})", name, fmt::join(styles.names(), ", ")));
  return 0;
}

// `tsun prepare`: the surface analysis of a scene's terrain, into its cache, and the shot's
// paper sheet and shadow map beside it.
int run_prepare(const RenderOptions& o) {
  const double before_main = seconds_since_process_start();
  const Log log = make_log();
  const StyleRegistry styles = all_styles(o.plugin_paths);
  const TerrainReaderRegistry readers = builtin_terrain_readers();
  const Scene scene = load_scene(o.scene, overrides_of(o), styles, readers);
  if (!o.stats.empty()) check_folder(o.stats, "stats");
  const std::vector<std::string> inputs = scene_inputs(scene);
  refuse_to_overwrite(o.stats, inputs);
  if (!o.cache.empty()) {
    check_folder(o.cache, "cache");
    refuse_to_overwrite(o.cache, inputs);
  }
  // The meshed terrain into the shot's cache as well, for the farm's tasks to read.
  const std::string shot_folder = shot_cache_folder_or_none(o.cache, log);
  const Terrain terrain = cached_terrain(readers, scene.terrain, shot_folder, log);
  const SurfaceParams params = surface_params_from(scene.surface);
  const uint64_t key = surface_cache_key(terrain.mesh, params);
  const std::string path = surface_cache_path(o.cache, key);
  refuse_to_overwrite(path, inputs);
  // The analysis is most of the work (a minute on a 4000x4000 DEM); the shot's caches the rest.
  Progress progress(Progress::parse(o.progress, isatty(STDOUT_FILENO)));
  progress.update(0, "surface analysis");
  auto t0 = std::chrono::steady_clock::now();
  const SurfaceAnalysis a = analyse_surface(
      terrain.mesh, params, [&](double done) { progress.update(0.9 * done, "surface analysis"); });
  const double analysis_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  write_surface_cache(path, key, a);
  const double write_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The shot's paper sheet (at its frames' size) and shadow map too, made as a render makes
  // them: a farm's tasks then only read them.
  if (!shot_folder.empty()) {
    progress.update(0.9, "paper sheet and shadow map");
    const ShotCache shot_cache{shot_folder, log};
    const ColourManager colour(find_ocio_config(""));
    const Shot shot(scene, terrain, styles, colour, &shot_cache);
  }
  progress.update(1, "done");
  progress.finish();
  size_t ridges = 0, points = 0;
  for (uint8_t r : a.ridge) ridges += r;
  for (uint32_t n : a.point_count) points += n;
  std::error_code size_error;
  const double bytes = double(std::filesystem::file_size(path, size_error));
  const double per_triangle = a.field.empty() ? 0 : bytes / double(a.field.size());
  fmt::print(
      "wrote {}: {} streamlines (AVG(S) {:.1f} faces, {} smoothing passes), {} ridge faces,"
      " {} faces skipped; {:.2f} s, {:.0f} bytes a triangle\n",
      path, a.streamline_count(), a.average_segments, a.smoothing_passes, ridges, a.skipped_faces,
      analysis_seconds, per_triangle);
  if (!o.stats.empty()) {
    const uintmax_t cache_bytes = fs::file_size(path);
    nlohmann::json j;
    j["tsun_version"] = TSUN_VERSION;
    j["scene"] = scene.file;
    j["cache"] = path;
    j["terrain"] = terrain_json(terrain);
    j["surface"] = {
        {"streamlines", a.streamline_count()},
        {"points", points},
        {"average_segments", a.average_segments},
        {"smoothing_passes", a.smoothing_passes},
        {"ridge_faces", ridges},
        {"skipped_faces", a.skipped_faces},
        {"lod_levels", a.lod_levels},
        {"bytes_per_triangle", per_triangle},
        {"seconds", analysis_seconds},
        {"write_seconds", write_seconds},
        {"cache_bytes", cache_bytes},
        {"cache_bytes_per_triangle", double(cache_bytes) / double(terrain.mesh.triangles.size())},
        {"peak_memory_mb", peak_memory_mb()}};
    j["before_main_seconds"] = before_main;
    j["process_seconds"] = seconds_since_process_start();
    write_stats(o.stats, j);
  }
  return 0;
}

// `tsun brushes` and `tsun papers`: a kind's presets and its parameters.
int run_presets(const PresetKind& kind, const std::string& name, const std::string& how_named) {
  if (!name.empty()) {
    const Preset preset = find_preset(kind, name, ".", {});
    fmt::print("{}  ({})\n  {}\n", preset.name, preset.file, preset.summary);
    for (const ParamDecl& p : kind.decls)
      fmt::print("  {:<22} {:<16} {}\n", p.name, to_string(preset.params.values().at(p.name)),
                 p.doc);
    return 0;
  }
  fmt::print("{}s ({}):\n", kind.what, how_named);
  for (const Preset& p : shipped_presets(kind)) fmt::print("  {:<10} {}\n", p.name, p.summary);
  fmt::print("\nparameters (any of them beside the preset overrides it):\n");
  for (const ParamDecl& p : kind.decls)
    fmt::print("  {:<22} {:<6} {:<8} {:<14} {}\n", p.name, to_string(p.type),
               to_string(p.default_value), range_of(p), p.doc);
  return 0;
}

// The one-line error of the contract. Library messages (OIIO's geterror) can hold several
// lines: fold them into one.
int fail(int status, std::string message) {
  for (size_t i; (i = message.find('\n')) != std::string::npos;)
    message.replace(i, 1, i + 1 == message.size() ? "" : "; ");
  fmt::print(stderr, "tsun: error: {}\n", message);
  return status;
}

}  // namespace
}  // namespace tsun

int main(int argc, char** argv) {
  using namespace tsun;
  use_huge_pages_for_large_blocks();
  install_temporary_cleanup();
  CLI::App app{"tsun: Chinese landscape painting of 3D terrain, as multi-layer OpenEXR"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tsun ") + TSUN_VERSION);
  int threads = 0;
  auto add_threads = [&](CLI::App* command) {
    command->add_option("--threads", threads, "worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
  };

  RenderOptions ro;
  CLI::App* render =
      app.add_subcommand("render", "render frames of a scene (or of a bare terrain file)");
  render->add_option("SCENE", ro.scene, "scene file (.yaml) or terrain file")->required();
  render->add_option("-f,--frames", ro.frames, "frames: 12, 1-24, 1-24x2, 1,5,10-12");
  render->add_option("-o,--output", ro.output, "output pattern, #### or $F4 for the frame");
  render->add_option("--preview", ro.preview, "preview pattern (.png or .jpg)");
  add_threads(render);
  render->add_flag("--skip-existing", ro.skip_existing, "do not re-render frames whose EXR exists");
  render
      ->add_option("--progress", ro.progress,
                   "alf, percent, bar or none (default: bar on a terminal)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  render->add_option("--stats", ro.stats, "write figures per frame to this JSON file");
  render->add_option("--ocio", ro.ocio, "OpenColorIO config (default: $OCIO, else tsun's own)");
  render->add_option("--set", ro.sets, "override a scene value: key.path=value")->take_all();
  render->add_option("--plugin-path", ro.plugin_paths,
                     "also load the style plugins (*.so) in this folder");
  render->add_option("--cache", ro.cache,
                     "surface analysis cache: a file, or a folder to keep it in "
                     "(default: $TSUN_CACHE_DIR or ~/.cache/tsun)");

  RenderOptions po;
  CLI::App* prepare =
      app.add_subcommand("prepare", "analyse a scene's terrain surface once, into its cache");
  prepare->add_option("SCENE", po.scene, "scene file (.yaml) or terrain file")->required();
  prepare->add_option("--cache", po.cache,
                      "cache file to write, or a folder to write it in "
                      "(default: $TSUN_CACHE_DIR or ~/.cache/tsun)");
  prepare->add_option("--stats", po.stats, "write figures to this JSON file");
  prepare->add_option("--plugin-path", po.plugin_paths,
                      "also load the style plugins (*.so) in this folder");
  prepare->add_option("--set", po.sets, "override a scene value: key.path=value")->take_all();
  add_threads(prepare);
  prepare
      ->add_option("--progress", po.progress,
                   "alf, percent, bar or none (default: bar on a terminal)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);

  StrokeOptions so;
  CLI::App* stroke =
      app.add_subcommand("stroke", "brush playground: paint a strokes file (chapter 5)");
  stroke->add_option("STROKES", so.file, "strokes file (.yaml)")->required();
  stroke->add_option("-o,--output", so.output, "output EXR")->required();
  stroke->add_option("--preview", so.preview, "preview image (.png or .jpg)");
  stroke->add_option("--stats", so.stats, "write figures to this JSON file");
  stroke->add_option("--ocio", so.ocio, "OpenColorIO config (default: $OCIO, else tsun's own)");
  add_threads(stroke);

  Paint2dOptions p2;
  CLI::App* paint2d =
      app.add_subcommand("paint2d", "hemp-fiber and axe-cut ts'un on a picture (chapter 6)");
  paint2d->add_option("PAINTING", p2.file, "painting file (.yaml): the picture and its regions");
  paint2d->add_option("-o,--output", p2.output, "output EXR");
  paint2d->add_option("--preview", p2.preview, "preview image (.png or .jpg)");
  paint2d->add_option("--stats", p2.stats, "write figures to this JSON file");
  paint2d->add_option("--mesh", p2.mesh,
                      "also draw the contours, painting meshes, corners and knots on the picture "
                      "(.png or .jpg), for placing regions");
  paint2d->add_option("--ocio", p2.ocio, "OpenColorIO config (default: $OCIO, else tsun's own)");
  paint2d->add_flag("--reference", p2.reference,
                    "print the region parameters (the reference in docs/paint2d.md) and exit");
  add_threads(paint2d);

  DropOptions dopt;
  CLI::App* drop = app.add_subcommand("drop", "diffusion playground: a drop of ink (chapter 4)");
  drop->add_option("--paper", dopt.paper, "paper preset, or a preset .yaml file");
  drop->add_option("--steps", dopt.steps, "diffusion steps to run")->check(CLI::Range(0, 1000000));
  drop->add_option("--humidity", dopt.humidity, "air humidity H, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  drop->add_option("--ink", dopt.ink, "fine or coarse (how the ink was ground)");
  drop->add_option("--size", dopt.size, "sheet size, papels")->check(CLI::Range(16, 8192));
  drop->add_option("--radius", dopt.radius, "drop radius, papels")->check(CLI::Range(1.0, 4096.0));
  drop->add_option("--water", dopt.water, "water per papel of the drop")
      ->check(CLI::Range(0.0, 1000.0));
  drop->add_option("-o,--output", dopt.output, "output EXR")->required();
  drop->add_option("--preview", dopt.preview, "preview image (.png or .jpg)");
  drop->add_option("--stats", dopt.stats, "write figures to this JSON file");
  drop->add_option("--ocio", dopt.ocio, "OpenColorIO config (default: $OCIO, else tsun's own)");
  drop->add_option("--set", dopt.sets, "paper.KEY=VALUE or diffusion.KEY=VALUE")->take_all();
  add_threads(drop);

  std::string paper_name;
  CLI::App* papers =
      app.add_subcommand("papers", "list the paper presets and the paper's parameters");
  papers->add_option("NAME", paper_name, "one preset (or a preset .yaml file) in full");

  std::string info_file;
  CLI::App* info =
      app.add_subcommand("info", "describe a scene, a terrain, a surface cache or an output EXR");
  info->add_option("FILE", info_file,
                   "scene, terrain, .tsurf, .tpaper, .tshadow or .tmesh cache, or EXR file")
      ->required();
  add_threads(info);

  std::string style_name;
  CLI::App* styles =
      app.add_subcommand("styles", "list the registered styles and their parameters");
  styles->add_option("NAME", style_name, "one style only");
  std::vector<std::string> style_plugins;
  bool style_markdown = false;
  styles->add_flag("--markdown", style_markdown, "print the style reference of docs/styles.md");
  bool style_json = false;
  styles->add_flag("--json", style_json,
                   "print the styles, their parameters and the paper and brush presets as JSON");
  styles->add_option("--plugin-path", style_plugins, "also load the style plugins in this folder");

  std::string brush_name;
  CLI::App* brushes =
      app.add_subcommand("brushes", "list the brush presets and the brush's parameters");
  brushes->add_option("NAME", brush_name, "one preset (or a preset .yaml file) in full");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(2, e.what());
  }

  try {
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0) {
      limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    threads);
    }
    // The commands that read or write images start loading OpenImageIO now, beside their own
    // start (core/image_io.h); its pools keep to the thread count too. A render starts it once
    // its threads are made (run_render).
    if (*render) check_image_io();
    if (*prepare || *info || *stroke || *drop || *paint2d) start_loading_image_io();
    if (*render) return run_render(ro);
    if (*prepare) return run_prepare(po);
    if (*info) return image_io().run_info(info_file);
    if (*stroke) return run_stroke(so);
    if (*drop) return run_drop(dopt);
    if (*paint2d) return run_paint2d(p2);
    if (*papers)
      return run_presets(paper_presets(), paper_name,
                         "paper.preset in a scene or strokes file, --paper for tsun drop");
    if (*brushes)
      return run_presets(
          brush_presets(), brush_name,
          "brush.preset in a scene, brush: {preset: NAME} in a style or strokes file");
    if (*styles) return run_styles(style_name, style_plugins, style_markdown, style_json);
  } catch (const InputError& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  return 0;
}
