#include "paint2d.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "output_paths.h"
#include "stats_json.h"
#include "tsun/core/error.h"
#include "tsun/core/image_io.h"
#include "tsun/output/colour.h"
#include "tsun/output/painting.h"
#include "tsun/picture/picture_strokes.h"
#include "tsun/render/ink.h"
#include "tsun/version.h"

namespace tsun {

int run_paint2d(const Paint2dOptions& o) {
  if (o.reference) {
    fmt::print("{}", painting_reference_markdown());
    return 0;
  }
  if (o.file.empty())
    throw InputError("tsun paint2d needs a painting file: tsun paint2d FILE.yaml -o OUT.exr");
  if (o.output.empty()) throw InputError("tsun paint2d needs an output: -o OUT.exr");
  check_image_outputs(o.output, o.preview, o.stats, {o.file, find_ocio_config(o.ocio)});
  if (!o.mesh.empty()) {
    check_folder(o.mesh, "mesh guide");
    refuse_to_overwrite(o.mesh, {o.file, find_ocio_config(o.ocio), o.output, o.preview});
  }
  const ColourManager colour(find_ocio_config(o.ocio));
  const PaintingFile file = load_painting_file(o.file, colour);
  for (const std::string& out : {o.output, o.preview, o.stats, o.mesh})
    refuse_to_overwrite(out, {file.picture.file});

  const PictureStrokes strokes = picture_strokes(file);
  if (!o.mesh.empty()) {
    image_io().write_mesh_guide(o.mesh, file, strokes);
    fmt::print("wrote {}\n", o.mesh);
  }
  const Grid<float>& lightness = file.picture.lightness;
  const int W = lightness.width(), H = lightness.height();
  const PaperSheet sheet = make_sheet(file.paper, W, H);
  InkResult ink = lay_ink(strokes.strokes, file.seed, strokes.layers, W, H, file.paper, sheet);
  const V3f paper_rgb = colour.picked_to_working(file.paper.params().color);
  const V3f ink_rgb = colour.picked_to_working(file.ink_color);
  Painting painting = compose(std::move(ink.canvas), paper_rgb, ink_rgb);
  const ExrHeader h = sheet_header(colour, paper_rgb, ink_rgb, file.file, file.canonical_text);
  write_painting(painting, {{"luminance.Y", lightness.data()}}, h, o.output, o.preview, colour);

  size_t knots = 0;
  for (const RegionStrokes& r : strokes.regions) knots += r.knots.size();
  fmt::print("wrote {}: {} regions, {} knots, {} strokes in {:.2f} s\n", o.output,
             file.regions.size(), knots, strokes.strokes.size(),
             ink.brush_seconds + ink.diffusion_seconds);
  if (!o.preview.empty()) fmt::print("wrote {}\n", o.preview);
  if (!o.stats.empty()) {
    nlohmann::json j;
    j["tsun_version"] = TSUN_VERSION;
    j["painting_file"] = file.file;
    j["picture"] = file.picture.file;
    j["picture_colour_space"] = file.picture.colour_space;
    j["output"] = o.output;
    for (const RegionStrokes& r : strokes.regions)
      j["regions"].push_back({{"knots", r.knots.size()}, {"strokes", r.texture.size()}});
    j["strokes"] = strokes.strokes.size();
    j["seconds"]["brush"] = ink.brush_seconds;
    j["seconds"]["diffusion"] = ink.diffusion_seconds;
    j["diffusion"] = diffusion_json(ink.diffusion);
    write_stats(o.stats, j);
  }
  return 0;
}

}  // namespace tsun
