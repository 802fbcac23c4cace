// The scene file reader. Every key is checked against what tsun knows, with the place it came
// from, so a typo in a farm template fails loudly instead of rendering the wrong shot.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tsun/brush/brush_params.h"
#include "tsun/core/yaml_reader.h"
#include "tsun/scene/frames.h"
#include "tsun/scene/gltf_file.h"
#include "tsun/scene/scene.h"
#include "tsun/style/registry.h"
#include "tsun/surface/analysis.h"
#include "tsun/terrain/registry.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

// An EXR compression as OpenImageIO names it; zip and zips may carry zlib's level, "zip:4".
std::string compression(const YamlReader& r, const YAML::Node& n) {
  const std::string v = r.string(n, "output.compression");
  const std::vector<std::string> names{"none",  "rle", "zip",  "zips", "piz",
                                       "pxr24", "b44", "b44a", "dwaa", "dwab"};
  const size_t colon = v.find(':');
  const std::string name = v.substr(0, colon);
  if (std::find(names.begin(), names.end(), name) == names.end())
    r.fail(n, "output.compression",
           fmt::format("output.compression = '{}' is not one of: {} (zip and zips may add a "
                       "level, zip:1 to zip:9)",
                       v, fmt::join(names, ", ")));
  if (colon != std::string::npos) {
    const std::string level = v.substr(colon + 1);
    if ((name != "zip" && name != "zips") || level.size() != 1 || level[0] < '1' || level[0] > '9')
      r.fail(n, "output.compression",
             fmt::format("output.compression = '{}': only zip and zips take a level, and it is "
                         "1 to 9 (zip:1 is the fastest)",
                         v));
  }
  return v;
}

void read_terrain(const YamlReader& r, const YAML::Node& n, const std::string& base, Scene& s) {
  r.keys(n, "terrain",
         {"source", "cell_size", "height_scale", "up", "nodata", "subdivision", "max_memory_mb"});
  if (!n["source"]) r.fail(n, "terrain", "terrain.source is missing: name a height map or mesh");
  TerrainSettings& t = s.terrain;
  std::string src = r.string(n["source"], "terrain.source");
  fs::path p(src);
  t.source = p.is_absolute() ? src : (fs::path(base) / p).lexically_normal().string();
  t.source_location = r.where(n["source"], "terrain.source");
  if (n["cell_size"]) t.cell_size = r.real(n["cell_size"], "terrain.cell_size", 1e-9, 1e9);
  if (n["height_scale"])
    t.height_scale = r.real(n["height_scale"], "terrain.height_scale", -1e9, 1e9);
  if (n["up"]) t.up = r.choice(n["up"], "terrain.up", {"y", "z"}) == "z" ? UpAxis::Z : UpAxis::Y;
  if (n["max_memory_mb"])
    t.max_memory_mb = r.real(n["max_memory_mb"], "terrain.max_memory_mb", 1, 1e9);
  if (n["nodata"]) t.nodata = r.real(n["nodata"], "terrain.nodata", -1e300, 1e300);
  if (const YAML::Node sub = n["subdivision"]) {
    r.keys(sub, "terrain.subdivision", {"level", "scheme", "max_memory_mb"});
    if (sub["level"])
      t.subdivision_level = int(r.integer(sub["level"], "terrain.subdivision.level", 0, 8));
    if (sub["scheme"]) {
      std::string scheme =
          r.choice(sub["scheme"], "terrain.subdivision.scheme", {"auto", "loop", "catmark"});
      t.subdivision_scheme = scheme == "loop"      ? SubdivisionScheme::Loop
                             : scheme == "catmark" ? SubdivisionScheme::Catmark
                                                   : SubdivisionScheme::Auto;
    }
    if (sub["max_memory_mb"])
      t.subdivision_max_memory_mb =
          r.real(sub["max_memory_mb"], "terrain.subdivision.max_memory_mb", 1, 1e9);
  }
}

void read_camera(const YamlReader& r, const YAML::Node& n, const std::string& folder, Scene& s) {
  r.keys(n, "camera", {"keys", "file", "rotation_order", "y_up", "fov", "fps"});
  if (n["file"] && n["keys"])
    r.fail(n["keys"], "camera.keys", "give camera.keys or camera.file, not both");
  for (const char* option : {"rotation_order", "y_up", "fov", "fps"})
    if (n[option] && !n["file"])
      r.fail(n[option], fmt::format("camera.{}", option),
             fmt::format("camera.{} is for camera files; this scene names none", option));
  if (n["file"]) {
    std::string file = r.string(n["file"], "camera.file");
    if (fs::path(file).is_relative()) file = (fs::path(folder) / file).string();
    if (!fs::exists(file))
      r.fail(n["file"], "camera.file", fmt::format("no such camera file: {}", file));
    std::string ext = fs::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != ".chan" && ext != ".gltf" && ext != ".glb")
      r.fail(
          n["file"], "camera.file",
          fmt::format("camera files are Nuke .chan or glTF (.gltf, .glb); '{}' is neither", file));
    const bool gltf = ext != ".chan";
    for (const char* option : {"rotation_order", "y_up", "fov"})
      if (gltf && n[option])
        r.fail(n[option], fmt::format("camera.{}", option),
               fmt::format("camera.{} is for .chan files; a glTF camera carries its own", option));
    if (!gltf && n["fps"])
      r.fail(n["fps"], "camera.fps", "camera.fps is for glTF files, whose keys are in seconds");
    s.camera.file_where = r.where(n["file"], "camera.file");
    if (gltf) {
      const double fps = n["fps"] ? r.real(n["fps"], "camera.fps", 0.001, 1e6) : 24;
      s.camera.track = read_gltf_camera(file, fps);
      return;
    }
    ChanOptions options;
    if (n["rotation_order"])
      options.rotation_order = r.choice(n["rotation_order"], "camera.rotation_order",
                                        {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"});
    if (n["y_up"]) options.y_up = r.boolean(n["y_up"], "camera.y_up");
    if (n["fov"]) options.fov = r.real(n["fov"], "camera.fov", 0.1, 179);
    s.camera.track = read_chan_file(file, options);
    return;
  }
  if (!n["keys"]) return;
  const YAML::Node keys = n["keys"];
  if (!keys.IsSequence() || keys.size() == 0)
    r.fail(keys, "camera.keys", "camera.keys must be a list of at least one key");
  for (size_t i = 0; i < keys.size(); ++i) {
    std::string path = fmt::format("camera.keys.{}", i);
    const YAML::Node k = keys[i];
    r.keys(k, path, {"frame", "position", "look_at", "fov"});
    for (const char* required : {"frame", "position", "look_at"})
      if (!k[required]) r.fail(k, path, fmt::format("{} has no '{}'", path, required));
    CameraKey key;
    key.where = r.where(k, path);
    key.frame = r.real(k["frame"], path + ".frame", -1e7, 1e7);
    key.position = r.vec3(k["position"], path + ".position");
    key.look_at = r.vec3(k["look_at"], path + ".look_at");
    if (k["fov"]) key.fov = r.real(k["fov"], path + ".fov", 0.1, 179);
    if ((key.position - key.look_at).length() <= 0)
      r.fail(k, path, fmt::format("{}: position and look_at are the same point", path));
    for (const CameraKey& other : s.camera.keys)
      if (other.frame == key.frame)
        r.fail(k["frame"], path + ".frame",
               fmt::format("two camera keys at frame {:g}", key.frame));
    s.camera.keys.push_back(key);
  }
}

void read_styles(const YamlReader& r, const YAML::Node& n, const StyleRegistry& registry,
                 const std::string& folder, Scene& s) {
  if (!n.IsSequence()) r.fail(n, "styles", "styles must be a list of {style: NAME, ...}");
  for (size_t i = 0; i < n.size(); ++i) {
    std::string path = fmt::format("styles.{}", i);
    const YAML::Node item = n[i];
    if (!item.IsMap() || !item["style"])
      r.fail(item, path, fmt::format("{} must be a map with a 'style' key", path));
    StyleInstance inst;
    inst.style = r.string(item["style"], path + ".style");
    inst.where = r.where(item, path);
    const StyleInfo* info = registry.find(inst.style);
    if (!info)
      r.fail(
          item["style"], path + ".style",
          fmt::format("unknown style '{}' (registered: {})", inst.style, join(registry.names())));
    inst.params = info->defaults();
    r.params(item, path, info->params, fmt::format("style '{}'", inst.style), inst.params,
             {"style", "brush", "region"});
    // The region's name in the CryptoRegion matte (styles may share one); without it the matte
    // names the style's own (frame_mattes).
    if (item["region"]) {
      inst.region = r.string(item["region"], path + ".region");
      if (inst.region.empty()) r.fail(item["region"], path + ".region", "a region needs a name");
    }
    inst.brush = s.brush.params;
    if (item["brush"])
      inst.brush = read_preset_map(r, item["brush"], path + ".brush", brush_presets(), folder,
                                   s.brush.params);
    for (const StyleInstance& other : s.styles)
      if (other.style == inst.style)
        r.fail(item, path,
               fmt::format("style '{}' is listed twice; each style paints one layer", inst.style));
    s.styles.push_back(std::move(inst));
  }
}

void read_rest(const YamlReader& r, const YAML::Node& root, Scene& s) {
  if (const YAML::Node n = root["light"]) {
    r.keys(n, "light", {"direction", "intensity", "ambient", "shadows", "stretch"});
    if (n["direction"]) {
      s.light.direction = r.vec3(n["direction"], "light.direction");
      if (s.light.direction->length() <= 0)
        r.fail(n["direction"], "light.direction", "light.direction must not be zero");
    }
    if (n["intensity"]) s.light.intensity = r.real(n["intensity"], "light.intensity", 0, 10);
    if (n["ambient"]) s.light.ambient = r.real(n["ambient"], "light.ambient", 0, 10);
    if (n["shadows"]) s.light.shadows = r.boolean(n["shadows"], "light.shadows");
    if (n["stretch"]) s.light.stretch = r.boolean(n["stretch"], "light.stretch");
  }
  if (const YAML::Node n = root["fog"]) {
    r.keys(n, "fog", {"enabled", "start", "half_distance", "luminance"});
    if (n["enabled"]) s.fog.enabled = r.boolean(n["enabled"], "fog.enabled");
    if (n["start"]) s.fog.start = r.real(n["start"], "fog.start", 0, 1e12);
    if (n["half_distance"])
      s.fog.half_distance = r.real(n["half_distance"], "fog.half_distance", 1e-9, 1e12);
    if (n["luminance"]) s.fog.luminance = r.real(n["luminance"], "fog.luminance", 0, 1);
  }
  if (const YAML::Node n = root["mist"]) {
    if (!n.IsSequence())
      r.fail(n, "mist", "mist must be a list of bands {from: M, to: M, below: M, soft: M}");
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string path = fmt::format("mist.{}", i);
      const YAML::Node b = n[i];
      if (!b.IsMap()) r.fail(b, path, fmt::format("{} must be a map {{from: M, to: M}}", path));
      r.keys(b, path, {"from", "to", "below", "soft", "density"});
      if (!b["from"] || !b["to"]) r.fail(b, path, fmt::format("{} needs from and to", path));
      MistBand band;
      band.from = r.real(b["from"], path + ".from", 0, 1e12);
      band.to = r.real(b["to"], path + ".to", 0, 1e12);
      if (band.to <= band.from)
        r.fail(b["to"], path + ".to", fmt::format("{}.to must be farther than from", path));
      if (b["below"]) band.below = r.real(b["below"], path + ".below", -1e9, 1e12);
      if (b["soft"]) band.soft = r.real(b["soft"], path + ".soft", 0, 1e12);
      if (b["density"]) band.density = r.real(b["density"], path + ".density", 0, 1);
      s.mist.push_back(band);
    }
  }
  if (const YAML::Node n = root["brush"]; n && n.IsMap()) {  // not a map: read_preset_map says so
    if (n["ink_color"]) s.brush.ink_color = r.triple(n["ink_color"], "brush.ink_color", 0, 1);
  }
  if (const YAML::Node n = root["render"]) {
    r.keys(n, "render", {"width", "height", "scale", "frames", "max_memory_mb", "debug_layers"});
    if (const YAML::Node d = n["debug_layers"]) {
      if (!d.IsSequence()) r.fail(d, "render.debug_layers", "render.debug_layers must be a list");
      for (size_t i = 0; i < d.size(); ++i)
        s.render.debug_layers.push_back(
            r.choice(d[i], fmt::format("render.debug_layers[{}]", i), {"streamline", "ridge"}));
    }
    if (n["width"]) s.render.width = int(r.integer(n["width"], "render.width", 1, 65536));
    if (n["height"]) s.render.height = int(r.integer(n["height"], "render.height", 1, 65536));
    if (n["scale"]) {
      // A proxy: the same painting at a fraction of the size (everything that shapes it is
      // measured at 1080 lines), e.g. --set render.scale=0.5.
      s.render.scale = r.real(n["scale"], "render.scale", 0.01, 8);
      s.render.width = std::max(1, int(std::lround(s.render.width * s.render.scale)));
      s.render.height = std::max(1, int(std::lround(s.render.height * s.render.scale)));
    }
    if (n["max_memory_mb"])
      s.render.max_memory_mb = r.real(n["max_memory_mb"], "render.max_memory_mb", 1, 1e9);
    if (n["frames"]) {
      try {
        s.render.frames = parse_frames(r.string(n["frames"], "render.frames"));
      } catch (const InputError& e) {
        r.fail(n["frames"], "render.frames", e.what());
      }
    }
    // Frame buffers hold about 64 bytes a pixel (view buffers, layers, the written image).
    double mb = double(s.render.width) * s.render.height * 64.0 / (1024.0 * 1024.0);
    if (mb > s.render.max_memory_mb) {
      const YAML::Node& at = n["width"] ? n["width"] : n;
      r.fail(at, "render.width",
             fmt::format("{}x{} needs about {:.0f} MB of frame buffers, more than "
                         "render.max_memory_mb = {:.0f}",
                         s.render.width, s.render.height, mb, s.render.max_memory_mb));
    }
  }
  if (const YAML::Node n = root["output"]) {
    r.keys(n, "output", {"path", "preview", "compression", "cryptomatte"});
    if (const YAML::Node c = n["cryptomatte"]) {
      if (!c.IsSequence())
        r.fail(c, "output.cryptomatte",
               "output.cryptomatte must be a list of style, region, stroke");
      for (size_t i = 0; i < c.size(); ++i) {
        const std::string type =
            r.choice(c[i], fmt::format("output.cryptomatte[{}]", i), {"style", "region", "stroke"});
        if (std::find(s.output.cryptomatte.begin(), s.output.cryptomatte.end(), type) !=
            s.output.cryptomatte.end())
          r.fail(c[i], fmt::format("output.cryptomatte[{}]", i),
                 fmt::format("output.cryptomatte lists '{}' twice", type));
        s.output.cryptomatte.push_back(type);
      }
    }
    if (n["path"]) s.output.path = r.string(n["path"], "output.path");
    if (n["preview"]) s.output.preview = r.string(n["preview"], "output.preview");
    if (n["compression"]) s.output.compression = compression(r, n["compression"]);
    // Cryptomatte ids are float bits: a lossy compression would turn them into other names.
    const std::string z = s.output.compression.substr(0, s.output.compression.find(':'));
    if (!s.output.cryptomatte.empty() && z != "none" && z != "rle" && z != "zip" && z != "zips" &&
        z != "piz")
      r.fail(n["compression"] ? n["compression"] : n, "output.compression",
             fmt::format("output.compression '{}' is lossy for 32-bit floats, and "
                         "output.cryptomatte's ids must stay exact: use none, rle, zip, zips "
                         "or piz",
                         z));
  }
  if (root["seed"]) s.seed = uint64_t(r.integer(root["seed"], "seed", 0, INT64_MAX));
}

}  // namespace

Override parse_override(const std::string& text) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected key.path=value", text));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

Scene load_scene(const std::string& path, const std::vector<Override>& overrides,
                 const StyleRegistry& styles, const TerrainReaderRegistry& readers) {
  Scene s;
  s.file = path;
  s.name = fs::path(path).stem().string();
  std::string base = fs::path(path).parent_path().string();
  if (!fs::exists(path)) throw InputError({path, 0, 0}, "no such file");
  if (fs::is_directory(path)) throw InputError({path, 0, 0}, "is a folder, not a scene or terrain");

  YAML::Node root;
  if (readers.handles(path)) {
    // A bare terrain file: the default shot around it.
    root = YAML::Node(YAML::NodeType::Map);
    root["terrain"]["source"] = fs::path(path).filename().string();
  } else {
    root = load_yaml_file(path, "scene file");
  }
  for (const Override& o : overrides) apply_override(root, o);

  YamlReader r(path, overrides);
  r.keys(root, "",
         {"terrain", "camera", "light", "fog", "mist", "paper", "diffusion", "surface", "brush",
          "styles", "render", "output", "seed"});
  if (!root["terrain"]) r.fail(root, "terrain", "the scene has no terrain");
  read_terrain(r, root["terrain"], base, s);
  if (root["camera"]) read_camera(r, root["camera"], base, s);
  read_rest(r, root, s);
  s.paper = read_paper_setup(r, root, base, {});
  s.surface = defaults_of(surface_param_decls());
  if (const YAML::Node n = root["surface"])
    r.params(n, "surface", surface_param_decls(), "surface", s.surface);
  const YAML::Node brush = root["brush"] ? root["brush"] : YAML::Node(YAML::NodeType::Map);
  s.brush.params = read_preset_map(r, brush, "brush", brush_presets(), base, {"ink_color"});
  s.brush.preset =
      brush["preset"] ? r.string(brush["preset"], "brush.preset") : brush_presets().fallback;
  if (root["styles"]) {
    read_styles(r, root["styles"], styles, base, s);
  } else {
    StyleInstance outline;
    outline.style = "outline";
    if (const StyleInfo* info = styles.find("outline")) outline.params = info->defaults();
    outline.brush = s.brush.params;
    s.styles.push_back(std::move(outline));
  }
  YAML::Emitter emitter;
  emitter << root;
  s.canonical_text = emitter.c_str();
  // Presets live in files the scene only names: their values belong in the scene's hash.
  for (const auto& [name, value] : s.paper.paper.values())
    s.canonical_text += fmt::format("# paper {}: {}\n", name, to_string(value));
  for (const StyleInstance& inst : s.styles)
    for (const auto& [name, value] : inst.brush.values())
      s.canonical_text += fmt::format("# {} brush {}: {}\n", inst.style, name, to_string(value));
  // And the camera file's poses.
  for (const CameraSample& c : s.camera.track.samples)
    s.canonical_text += fmt::format("# camera {} {} {} {} {} {} {} {} {} {} {}\n", c.frame,
                                    c.position.x, c.position.y, c.position.z, c.forward.x,
                                    c.forward.y, c.forward.z, c.up.x, c.up.y, c.up.z, c.fov);
  return s;
}

}  // namespace tsun
