#include "tsun/picture/painting_file.h"

#include <yaml-cpp/yaml.h>

#include "tsun/core/budget.h"
#include "tsun/core/image_io.h"

#include <fmt/format.h>

#include <filesystem>

#include "tsun/core/yaml_reader.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string>& style_names() {
  static const std::vector<std::string> names{"hemp_fiber", "axe_cut"};
  return names;
}

const std::vector<ParamDecl>& outline_decls() {
  static const std::vector<ParamDecl> d{
      ParamDecl::boolean("enabled", true, "draw each contour as an outline stroke"),
      ParamDecl::real("size", 2, 0.2, 100, "brush size: the semi-axis B, pixels"),
      ParamDecl::real("pressure", 0.8, 0.05, 1, "pressure at the control points"),
      ParamDecl::real("ink", 0.95, 0, 1, "ink tone"),
      ParamDecl::real("tension", 0, -1, 1, "Cardinal spline tension of the contour"),
  };
  return d;
}

V2d point(const YamlReader& r, const YAML::Node& n, const std::string& path) {
  const V2f p = r.vec2(n, path, -1e6, 1e6);
  return V2d(p.x, p.y);
}

}  // namespace

PaintingFile load_painting_file(const std::string& path, const ColourManager& colour) {
  YAML::Node root = load_yaml_file(path, "painting file");
  YamlReader r(path);
  const std::string folder = fs::path(path).parent_path().string();
  PaintingFile out;
  out.file = path;
  r.keys(root, "",
         {"picture", "colorspace", "paper", "diffusion", "ink_color", "seed", "brush", "outline",
          "regions"});
  // The picture, relative to the file.
  if (!root["picture"]) r.fail(root, "picture", "the file names no picture: add 'picture: FILE'");
  std::string picture = r.string(root["picture"], "picture");
  if (fs::path(picture).is_relative()) picture = (fs::path(folder) / picture).string();
  if (!fs::exists(picture))
    r.fail(root["picture"], "picture", fmt::format("no such picture: {}", picture));
  std::string space;
  if (root["colorspace"]) {
    space = r.string(root["colorspace"], "colorspace");
    if (!colour.has_space(space))
      r.fail(
          root["colorspace"], "colorspace",
          fmt::format("the OCIO config {} has no colour space '{}'", colour.config_path(), space));
  }
  out.picture = image_io().load_picture(picture, space, colour);
  const int W = out.picture.lightness.width(), H = out.picture.lightness.height();
  // The sheet is the picture's size: a float per papel for the three layers and about 16 more.
  if (const double mb = double(W) * H * 4 * (16 + 3) / (1024.0 * 1024); mb > max_memory_mb())
    r.fail(root["picture"], "picture",
           fmt::format("a sheet the picture's size ({}x{}) takes {}", W, H, memory_limit_text(mb)));

  out.paper = read_paper_setup(r, root, folder, {});
  if (root["ink_color"]) out.ink_color = r.triple(root["ink_color"], "ink_color", 0, 1);
  if (root["seed"]) out.seed = uint64_t(r.integer(root["seed"], "seed", 0, INT64_MAX));
  const ParamSet brush =
      read_preset_map(r, root["brush"] ? root["brush"] : YAML::Node(YAML::NodeType::Map), "brush",
                      brush_presets(), folder);
  {
    const YAML::Node n = root["outline"] ? root["outline"] : YAML::Node(YAML::NodeType::Map);
    ParamSet o = defaults_of(outline_decls());
    r.params(n, "outline", outline_decls(), "outline", o, {"brush"});
    out.outline.enabled = o.boolean("enabled"), out.outline.size = o.real("size");
    out.outline.pressure = o.real("pressure"), out.outline.ink = o.real("ink");
    out.outline.tension = o.real("tension");
    out.outline.brush = brush_params_from(
        n["brush"] ? read_preset_map(r, n["brush"], "outline.brush", brush_presets(), folder, brush)
                   : brush);
  }

  const YAML::Node list = root["regions"];
  if (!list) r.fail(root, "regions", "the file has no regions: add a 'regions' list");
  if (!list.IsSequence() || list.size() == 0)
    r.fail(list, "regions", "regions must be a list of one or more regions");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = fmt::format("regions[{}]", i);
    const YAML::Node n = list[i];
    if (!n.IsMap()) r.fail(n, p, fmt::format("{} must be a map (style, contour, corners, ...)", p));
    if (!n["style"])
      r.fail(n, p + ".style", fmt::format("{} has no style ({})", p, join(style_names())));
    const PictureStyle style = r.choice(n["style"], p + ".style", style_names()) == "axe_cut"
                                   ? PictureStyle::AxeCut
                                   : PictureStyle::HempFiber;
    const std::vector<ParamDecl> decls = texture_param_decls_2d(style);
    ParamSet values = defaults_of(decls);
    r.params(n, p, decls, p, values, {"style", "contour", "corners", "brush", "contour_tension"});
    {
      // Placing knots (place_knots) throws darts over the region and looks for neighbours in
      // cells of the smaller radius, as far as the larger: the work grows with the square of
      // their ratio, the cell grid with the picture over the smaller radius squared. Predicted
      // over the whole picture before a dart is thrown.
      const double r1 = values.real("exclusive_radius"), r2 = values.real("exclusive_radius_lit");
      const double r_dark = std::min(r1, r2), r_max = std::max(r1, r2);
      const double darts = std::min(4e6, 40.0 * W * H / (M_PI * r_dark * r_dark));
      const double reach = std::ceil(r_max / r_dark), cells = (2 * reach + 1) * (2 * reach + 1);
      const double grid_mb = std::ceil(W / r_dark) * std::ceil(H / r_dark) * 24 / (1024.0 * 1024);
      if (darts * cells > max_work())
        r.fail(n, p,
               fmt::format("{}: exclusive radii {} and {} make the knot search {}", p, r1, r2,
                           work_limit_text(darts * cells)));
      if (grid_mb > max_memory_mb())
        r.fail(n, p,
               fmt::format("{}: exclusive radius {} makes the knot grid {}", p, r_dark,
                           memory_limit_text(grid_mb)));
    }

    // The contour: a closed path, its last point repeating the first.
    const YAML::Node c = n["contour"];
    if (!c) r.fail(n, p + ".contour", fmt::format("{} has no contour", p));
    if (!c.IsSequence() || c.size() < 4)
      r.fail(
          c, p + ".contour",
          fmt::format("{}.contour must list at least three [x, y] points and the first again", p));
    std::vector<V2d> pts;
    for (size_t k = 0; k < c.size(); ++k)
      pts.push_back(point(r, c[k], fmt::format("{}.contour[{}]", p, k)));
    if ((pts.back() - pts.front()).length() > 1e-9)
      r.fail(
          c[c.size() - 1], p + ".contour",
          fmt::format("{}.contour is open: its last point [{}, {}] must repeat the first [{}, {}]",
                      p, pts.back().x, pts.back().y, pts.front().x, pts.front().y));
    pts.pop_back();
    const double tension = n["contour_tension"]
                               ? r.real(n["contour_tension"], p + ".contour_tension", -1, 1)
                               : out.outline.tension;
    Contour contour(pts, tension);
    if (auto crossing = contour.self_crossing())
      r.fail(c, p + ".contour",
             fmt::format("{}.contour crosses itself (between control points {} and {})", p,
                         contour.span_of_edge(crossing->first),
                         contour.span_of_edge(crossing->second)));

    // The corner points, inside the picture.
    const YAML::Node k = n["corners"];
    if (!k) r.fail(n, p + ".corners", fmt::format("{} has no corners (lu, ld, ru, rd)", p));
    if (!k.IsMap())
      r.fail(k, p + ".corners", fmt::format("{}.corners must be a map lu, ld, ru, rd", p));
    r.keys(k, p + ".corners", {"lu", "ld", "ru", "rd"});
    Corners corners;
    for (auto [name, into] : {std::pair{"lu", &corners.lu}, std::pair{"ld", &corners.ld},
                              std::pair{"ru", &corners.ru}, std::pair{"rd", &corners.rd}}) {
      const std::string cp = fmt::format("{}.corners.{}", p, name);
      if (!k[name]) r.fail(k, cp, fmt::format("{} is missing", cp));
      *into = point(r, k[name], cp);
      if (into->x < 0 || into->y < 0 || into->x > W || into->y > H)
        r.fail(k[name], cp,
               fmt::format("{} [{}, {}] is outside the picture ({} x {})", cp, into->x, into->y, W,
                           H));
    }
    std::string why;
    std::optional<PaintingMesh> mesh = PaintingMesh::make(contour, corners, why);
    if (!mesh) r.fail(k, p + ".corners", fmt::format("{}: {}", p, why));
    if (auto cell = mesh->folded_cell())
      r.fail(
          k, p + ".corners",
          fmt::format("{}: the painting mesh folds over at cell ({}, {}); move the corner points "
                      "nearer the rock's corners",
                      p, cell->first, cell->second));
    PaintingRegion region{
        style,
        contour,
        *mesh,
        texture_params_2d_from(values),
        brush_params_from(n["brush"] ? read_preset_map(r, n["brush"], p + ".brush", brush_presets(),
                                                       folder, brush)
                                     : brush),
        corners};
    out.regions.push_back(std::move(region));
  }
  YAML::Emitter emitter;
  emitter << root;
  out.canonical_text = emitter.c_str();
  return out;
}

std::string painting_reference_markdown() {
  return "Region parameters, `style: hemp_fiber` (vertical brush):\n\n" +
         params_markdown_table(texture_param_decls_2d(PictureStyle::HempFiber)) +
         "\nRegion parameters, `style: axe_cut` (slanted brush):\n\n" +
         params_markdown_table(texture_param_decls_2d(PictureStyle::AxeCut)) +
         "\n`outline:`, the contours drawn as outline strokes:\n\n" +
         params_markdown_table(outline_decls());
}

}  // namespace tsun
