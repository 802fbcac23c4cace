#include "tsun/brush/strokes_file.h"

#include <yaml-cpp/yaml.h>

#include "tsun/brush/bristles.h"
#include "tsun/core/budget.h"

#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "tsun/core/yaml_reader.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

// A value given once for the whole stroke or once per control point.
std::vector<float> per_point(const YamlReader& r, const YAML::Node& n, const std::string& path,
                             size_t count, double min, double max, float fallback) {
  if (!n) return std::vector<float>(count, fallback);
  if (n.IsSequence()) {
    if (n.size() != count)
      r.fail(n, path,
             fmt::format("{} has {} values for {} control points; give one number or one per point",
                         path, n.size(), count));
    std::vector<float> out;
    for (size_t i = 0; i < count; ++i)
      out.push_back(float(r.real(n[i], fmt::format("{}[{}]", path, i), min, max)));
    return out;
  }
  return std::vector<float>(count, float(r.real(n, path, min, max)));
}

}  // namespace

StrokeSheet load_strokes_file(const std::string& path) {
  YAML::Node root = load_yaml_file(path, "strokes file");
  YamlReader r(path);
  const std::string folder = fs::path(path).parent_path().string();
  StrokeSheet sheet;
  sheet.file = path;
  r.keys(root, "", {"paper", "diffusion", "ink_color", "seed", "brush", "layers", "strokes"});
  sheet.paper = read_paper_setup(r, root, folder, {"width", "height"});
  if (const YAML::Node n = root["paper"]) {
    if (n["width"]) sheet.width = int(r.integer(n["width"], "paper.width", 1, 16384));
    if (n["height"]) sheet.height = int(r.integer(n["height"], "paper.height", 1, 16384));
  }
  if (root["ink_color"]) sheet.ink_color = r.triple(root["ink_color"], "ink_color", 0, 1);
  if (root["seed"]) sheet.seed = uint64_t(r.integer(root["seed"], "seed", 0, INT64_MAX));
  const ParamSet brush =
      read_preset_map(r, root["brush"] ? root["brush"] : YAML::Node(YAML::NodeType::Map), "brush",
                      brush_presets(), folder);
  if (const YAML::Node n = root["layers"]) {
    if (!n.IsSequence() || n.size() == 0)
      r.fail(n, "layers", "layers must be a list of layer names");
    sheet.layers.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      std::string name = r.string(n[i], fmt::format("layers[{}]", i));
      bool ok = !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") ==
                                     std::string::npos;
      if (!ok)
        r.fail(n[i], "layers",
               fmt::format("layer name '{}' must be lower-case letters, digits, _", name));
      for (const std::string& other : sheet.layers)
        if (other == name) r.fail(n[i], "layers", fmt::format("layer '{}' is listed twice", name));
      if (name == "ink" || name == "water")
        r.fail(n[i], "layers", fmt::format("'{}' is a layer tsun writes itself", name));
      sheet.layers.push_back(name);
    }
  }
  const YAML::Node list = root["strokes"];
  if (!list) r.fail(root, "strokes", "the file has no strokes: add a 'strokes' list");
  if (!list.IsSequence()) r.fail(list, "strokes", "strokes must be a list");
  // The sheet: a float per papel for each layer and about 16 more (ink, water, the paper's
  // fibres and the diffusion's fields), checked before anything is allocated.
  const double sheet_mb =
      double(sheet.width) * sheet.height * 4 * (16 + double(sheet.layers.size())) / (1024.0 * 1024);
  if (sheet_mb > max_memory_mb())
    r.fail(root["paper"] ? root["paper"] : root, "paper",
           fmt::format("a {}x{} sheet with {} layers takes {}", sheet.width, sheet.height,
                       sheet.layers.size(), memory_limit_text(sheet_mb)));
  double work = 0;
  std::set<uint64_t> ids;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("strokes[{}]", i);
    const YAML::Node n = list[i];
    r.keys(n, p,
           {"points", "a", "b", "pressure", "ink", "along", "technique", "tension", "layer", "id",
            "start", "brush"});
    Stroke s;
    s.id = n["id"] ? uint64_t(r.integer(n["id"], p + ".id", 0, INT64_MAX)) : uint64_t(i);
    if (!ids.insert(s.id).second)
      r.fail(
          n["id"] ? n["id"] : n, p + ".id",
          fmt::format("{}: id {} is used by another stroke (ids key the brush's noise)", p, s.id));
    const YAML::Node pts = n["points"];
    if (!pts) r.fail(n, p, fmt::format("{} has no points", p));
    if (!pts.IsSequence() || pts.size() < 2)
      r.fail(pts, p + ".points",
             fmt::format("{}.points must be a list of at least two [x, y] control points", p));
    const size_t count = pts.size();
    auto a = per_point(r, n["a"], p + ".a", count, 0, 1e4, 2);
    auto b = per_point(r, n["b"], p + ".b", count, 0, 1e4, 4);
    auto pressure = per_point(r, n["pressure"], p + ".pressure", count, 0, 1, 1);
    auto ink = per_point(r, n["ink"], p + ".ink", count, 0, 1, 1);
    auto along = per_point(r, n["along"], p + ".along", count, 0, 100, -1);  // unset: arc length
    for (size_t k = 0; k < count; ++k) {
      StrokePoint sp;
      sp.position = r.vec2(pts[k], fmt::format("{}.points[{}]", p, k), -1e6, 1e6);
      sp.a = a[k], sp.b = b[k], sp.pressure = pressure[k], sp.ink = ink[k], sp.along = along[k];
      s.points.push_back(sp);
    }
    if (n["technique"])
      s.technique = r.choice(n["technique"], p + ".technique", {"vertical", "slanted"}) == "slanted"
                        ? Technique::Slanted
                        : Technique::Vertical;
    if (n["tension"]) s.tension = float(r.real(n["tension"], p + ".tension", -1, 1));
    if (n["start"]) s.start = uint32_t(r.integer(n["start"], p + ".start", 0, 1000000));
    if (n["layer"]) {
      s.layer = -1;
      std::string name = r.string(n["layer"], p + ".layer");
      for (size_t l = 0; l < sheet.layers.size(); ++l)
        if (sheet.layers[l] == name) s.layer = int(l);
      if (s.layer < 0)
        r.fail(n["layer"], p + ".layer",
               fmt::format("no layer '{}' (layers: {})", name, join(sheet.layers)));
    }
    s.brush = brush_params_from(
        n["brush"] ? read_preset_map(r, n["brush"], p + ".brush", brush_presets(), folder, brush)
                   : brush);
    // The brush's work and its dry-out table grow with bristles x length: predicted from the
    // control polygon (the spline is close to it) before a bristle moves.
    double length = 2;
    for (size_t k = 1; k < s.points.size(); ++k)
      length += (s.points[k].position - s.points[k - 1].position).length();
    const double bristles =
        double(bristle_sites(s.brush.base_angle, s.brush.bristles_per_radius).size());
    work += bristles * length;
    if (work > max_work())
      r.fail(n, p,
             fmt::format("the strokes up to {} take {} bristles x {:.0f} pixels: {}", p, bristles,
                         length, work_limit_text(work)));
    if (s.brush.dry_out > 0 && bristles * length / (1024.0 * 1024.0) > max_memory_mb())
      r.fail(n, p,
             fmt::format("{}'s dry-out table ({} bristles x {:.0f} pixels) takes {}", p, bristles,
                         length, memory_limit_text(bristles * length / (1024.0 * 1024.0))));
    sheet.strokes.push_back(std::move(s));
  }
  YAML::Emitter emitter;
  emitter << root;
  sheet.canonical_text = emitter.c_str();
  return sheet;
}

}  // namespace tsun
