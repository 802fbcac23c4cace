#include "info.h"

#include "tsun/core/image_file.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

#include "tsun/core/log.h"
#include "tsun/core/path.h"
#include "tsun/paper/paper_cache.h"
#include "tsun/scene/scene.h"
#include "tsun/style/registry.h"
#include "tsun/surface/surface_cache.h"
#include "tsun/terrain/registry.h"
#include "tsun/terrain/terrain.h"
#include "tsun/terrain/terrain_cache.h"
#include "tsun/view/shadow_cache.h"

namespace tsun {
namespace {

// A terrain as loaded or as its cache holds it; `label` says which file it came from.
void print_terrain_mesh(const Terrain& t, const std::string& label) {
  const Box3f& b = t.mesh.bounds;
  fmt::print("terrain   {}\n", label);
  fmt::print("format    {}\n", t.source.format);
  if (t.source.grid_columns)
    fmt::print("grid      {} x {} samples, cell {} m, {} no-data samples\n", t.source.grid_columns,
               t.source.grid_rows, t.source.cell_size, t.source.nodata_samples);
  size_t borders = 0;
  for (const MeshEdge& e : t.edges) borders += e.f1 < 0;
  fmt::print("mesh      {} vertices, {} triangles, {} edges ({} on borders)\n",
             t.mesh.positions.size(), t.mesh.triangles.size(), t.edges.size(), borders);
  fmt::print("bounds    x {:.6g}..{:.6g}  y {:.6g}..{:.6g}  z {:.6g}..{:.6g} (m)\n", b.min.x,
             b.max.x, b.min.y, b.max.y, b.min.z, b.max.z);
  fmt::print("heights   {:.6g}..{:.6g} m (relief {:.6g} m)\n", b.min.y, b.max.y, b.max.y - b.min.y);
}

void print_terrain(const TerrainSettings& settings, const TerrainReaderRegistry& readers) {
  Log log([](Log::Level, const std::string& m) { fmt::print(stderr, "tsun: warning: {}\n", m); });
  print_terrain_mesh(load_terrain(readers, settings, log), settings.source);
}

void print_exr(const std::string& path) {
  auto in = open_image_file(path, "the image");
  const OIIO::ImageSpec& s = in->spec();
  fmt::print("image     {}  {} x {}, {} channels, {}\n", path, s.width, s.height, s.nchannels,
             in->format_name());
  fmt::print("channels ");
  for (const std::string& c : s.channelnames) fmt::print(" {}", c);
  fmt::print("\n");
  for (const auto& p : s.extra_attribs) {
    std::string value = s.metadata_val(p, true);
    if (value.size() > 200) value = value.substr(0, 200) + "...";
    fmt::print("  {:<22} {}\n", p.name().string(), value);
  }
  // Cryptomatte: each type's ranks (two a layer, NAME00 ...) and the names its manifest holds,
  // counted by what comes before the first '/' (a stroke's style).
  for (const auto& p : s.extra_attribs) {
    const std::string n = p.name().string();
    if (n.rfind("cryptomatte/", 0) != 0 || n.size() < 5 || n.substr(n.size() - 5) != "/name")
      continue;
    const std::string type = p.get_string(), key = n.substr(0, n.size() - 5);
    int ranks = 0;
    for (const std::string& c : s.channelnames)
      if (c.size() == type.size() + 4 && c.rfind(type, 0) == 0 &&
          (c.substr(c.size() - 2) == ".R" || c.substr(c.size() - 2) == ".B"))
        ++ranks;
    std::map<std::string, size_t> groups;
    size_t names = 0;
    if (const OIIO::ParamValue* m = s.find_attribute(key + "/manifest")) {
      const nlohmann::json manifest = nlohmann::json::parse(m->get_string(), nullptr, false);
      if (manifest.is_object())
        for (const auto& [name, id] : manifest.items())
          ++names, ++groups[name.substr(0, name.find('/'))];
    }
    std::string by;
    if (groups.size() > 1 || (groups.size() == 1 && groups.begin()->second > 1))
      for (const auto& [g, count] : groups)
        by += fmt::format("{}{} {}", by.empty() ? " (" : ", ", g, count);
    fmt::print("matte     {}: {} ranks, {} names{}\n", type, ranks, names,
               by.empty() ? "" : by + ")");
  }
}

}  // namespace

int run_info(const std::string& path) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw InputError({path, 0, 0}, "no such file");
  const std::string ext = lower_extension(path);
  const TerrainReaderRegistry readers = builtin_terrain_readers();
  if (ext == ".tsurf") {
    const CacheRead r = read_surface_cache(path, surface_cache_file_key(path));
    if (r.state != CacheState::Valid)
      throw InputError({path, 0, 0}, fmt::format("not a usable surface cache: {}", r.why));
    const SurfaceAnalysis& a = r.analysis;
    size_t ridges = 0;
    for (uint8_t x : a.ridge) ridges += x;
    fmt::print("surface cache {} (checksum good, key {:016x})\n", path,
               surface_cache_file_key(path));
    fmt::print("faces       {} ({} skipped by the topology)\n", a.field.size(), a.skipped_faces);
    size_t points = 0;
    for (uint32_t n : a.point_count) points += n;
    fmt::print("streamlines {} ({} points, AVG(S) {:.1f} faces, {} smoothing passes)\n",
               a.streamline_count(), points, a.average_segments, a.smoothing_passes);
    fmt::print("ridge faces {}\nLOD levels  {}\n", ridges, a.lod_levels);
    return 0;
  }
  if (ext == ".tpaper") {
    const PaperCacheHeader h = paper_cache_file_header(path);
    if (h.key == 0) throw InputError({path, 0, 0}, "not a tsun paper cache");
    const PaperCacheRead r = read_paper_cache(path, h.key, h.width, h.height);
    if (r.state != CacheState::Valid)
      throw InputError({path, 0, 0}, fmt::format("not a usable paper cache: {}", r.why));
    const PaperSheet& s = r.sheet;
    double sum = 0, lo = 1e30, hi = -1e30;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const double a = s.absorbency[s.index(x, y)];
        sum += a, lo = std::min(lo, a), hi = std::max(hi, a);
      }
    fmt::print("paper sheet {} (checksum good, key {:016x})\n", path, h.key);
    fmt::print("papels      {} x {} (absorbency, hole and eight direction weights each)\n", s.width,
               s.height);
    fmt::print("absorbency  {:.3f} on average, {:.3f} to {:.3f}\n",
               sum / (double(s.width) * s.height), lo, hi);
    return 0;
  }
  if (ext == ".tshadow") {
    const uint64_t key = shadow_cache_file_key(path);
    if (key == 0) throw InputError({path, 0, 0}, "not a tsun shadow cache");
    const ShadowCacheRead r = read_shadow_cache(path, key);
    if (r.state != CacheState::Valid)
      throw InputError({path, 0, 0}, fmt::format("not a usable shadow cache: {}", r.why));
    const ShadowMap::Frame f = r.map->frame();
    fmt::print("shadow map  {} (checksum good, key {:016x})\n", path, key);
    fmt::print("cells       {} x {}, {:.4g} apart\n", r.map->depths().width(),
               r.map->depths().height(), f.cell);
    fmt::print("light from  ({:.3f}, {:.3f}, {:.3f})\n", f.towards.x, f.towards.y, f.towards.z);
    return 0;
  }
  if (ext == ".tmesh") {
    const uint64_t key = terrain_cache_file_key(path);
    if (key == 0) throw InputError({path, 0, 0}, "not a tsun terrain cache");
    const TerrainCacheRead r = read_terrain_cache(path, key);
    if (r.state != CacheState::Valid)
      throw InputError({path, 0, 0}, fmt::format("not a usable terrain cache: {}", r.why));
    print_terrain_mesh(*r.terrain, fmt::format("{} (checksum good, key {:016x})", path, key));
    for (const std::string& w : r.warnings) fmt::print("warned    {}\n", w);
    return 0;
  }
  if (ext == ".exr") {
    // An EXR may be a height map too; a tsun frame says so in its header.
    auto in = open_image_file(path, "the image");
    if (in->spec().find_attribute("tsun:version")) {
      in.reset();
      print_exr(path);
      return 0;
    }
  }
  if (readers.handles(path)) {
    TerrainSettings t;
    t.source = path;
    t.source_location = {path, 0, 0};
    print_terrain(t, readers);
    return 0;
  }
  const StyleRegistry styles = builtin_styles();
  Scene s = load_scene(path, {}, styles, readers);
  fmt::print("scene     {}\n", s.file);
  fmt::print("render    {} x {}{}, {} frames ({}..{})\n", s.render.width, s.render.height,
             s.render.scale != 1 ? fmt::format(" (scale {:g})", s.render.scale) : "",
             s.render.frames.size(), s.render.frames.front(), s.render.frames.back());
  const CameraTrack& track = s.camera.track;
  std::string camera = s.camera.keys.empty() ? std::string("default framing")
                                             : fmt::format("{} keys", s.camera.keys.size());
  if (!track.samples.empty())
    camera = track.still ? fmt::format("{} (still)", track.file)
                         : fmt::format("{}, frames {}..{}", track.file, track.samples.front().frame,
                                       track.samples.back().frame);
  fmt::print("camera    {}\n", camera);
  if (!track.samples.empty() && !track.still)
    if (const std::string missing = missing_frames(track, s.render.frames); !missing.empty())
      fmt::print("warning   the camera file has no frames {} of render.frames\n", missing);
  std::string names;
  for (const StyleInstance& st : s.styles) names += (names.empty() ? "" : ", ") + st.style;
  fmt::print("styles    {}\n", names.empty() ? "(none)" : names);
  const DiffusionSettings d = s.paper.diffusion_settings();
  fmt::print("paper     {} (seed {}); ink {}\n", s.paper.preset, s.paper.seed,
             d.enabled
                 ? fmt::format("diffuses, humidity {:g}, at most {} steps", d.humidity, d.max_steps)
                 : std::string("as laid (diffusion off)"));
  fmt::print("brush     {}\n", s.brush.preset);
  bool surface = !s.render.debug_layers.empty();
  for (const StyleInstance& st : s.styles)
    if (const StyleInfo* info = styles.find(st.style)) surface = surface || info->needs_surface;
  if (surface) {
    const SurfaceParams sp = surface_params_from(s.surface);
    fmt::print("surface   analysis needed (alpha {:g}); cache: tsun prepare {}\n", sp.alpha, path);
  }
  fmt::print("output    {}\n", s.output.path.empty() ? s.name + ".####.exr" : s.output.path);
  print_terrain(s.terrain, readers);
  return 0;
}

}  // namespace tsun
