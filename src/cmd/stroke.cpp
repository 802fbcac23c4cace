#include "stroke.h"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "output_paths.h"
#include "stats_json.h"
#include "tsun/brush/hairy_brush.h"
#include "tsun/brush/strokes_file.h"
#include "tsun/core/error.h"
#include "tsun/core/hash.h"
#include "tsun/output/atomic_file.h"
#include "tsun/output/colour.h"
#include "tsun/output/painting.h"
#include "tsun/render/ink.h"
#include "tsun/version.h"

namespace fs = std::filesystem;

namespace tsun {

int run_stroke(const StrokeOptions& o) {
  check_image_outputs(o.output, o.preview, o.stats, {o.file, find_ocio_config(o.ocio)});
  const StrokeSheet sheet = load_strokes_file(o.file);
  const ColourManager colour(find_ocio_config(o.ocio));

  const PaperSheet paper_sheet = make_sheet(sheet.paper, sheet.width, sheet.height);
  InkResult ink_laid = lay_ink(sheet.strokes, sheet.seed, sheet.layers, sheet.width, sheet.height,
                               sheet.paper, paper_sheet);
  const BrushStats& stats = ink_laid.brush;
  const double seconds = ink_laid.brush_seconds + ink_laid.diffusion_seconds;
  Canvas& canvas = ink_laid.canvas;
  const V3f paper = colour.picked_to_working(sheet.paper.params().color);
  const V3f ink = colour.picked_to_working(sheet.ink_color);
  Painting painting = compose(std::move(canvas), paper, ink);
  const ExrHeader h = sheet_header(colour, paper, ink, sheet.file, sheet.canonical_text);
  write_painting(painting, {}, h, o.output, o.preview, colour);
  fmt::print("wrote {}: {} strokes, {} bristle deposits in {:.3f} s\n", o.output, stats.strokes,
             stats.bristle_deposits, seconds);
  if (!o.preview.empty()) fmt::print("wrote {}\n", o.preview);
  if (!o.stats.empty()) {
    nlohmann::json j;
    j["tsun_version"] = TSUN_VERSION;
    j["strokes_file"] = sheet.file;
    j["output"] = o.output;
    j["strokes"] = stats.strokes;
    j["bristle_deposits"] = stats.bristle_deposits;
    j["seconds"]["brush"] = ink_laid.brush_seconds;
    j["seconds"]["diffusion"] = ink_laid.diffusion_seconds;
    j["diffusion"] = diffusion_json(ink_laid.diffusion);
    for (size_t i = 0; i < sheet.layers.size(); ++i) {
      double sum = 0;
      const Grid<float>& l = painting.canvas.layer(int(i));
      for (size_t p = 0; p < l.size(); ++p) sum += l.data()[p];
      j["coverage"][sheet.layers[i]] = sum / double(l.size());
    }
    write_stats(o.stats, j);
  }
  return 0;
}

}  // namespace tsun
