// The input of `tsun paint2d` (thesis chapter 6): a picture, the paper, and the regions to
// texture, each a rock contour with its painting mesh's corner points, a style and the
// parameters of its strokes. Every value is checked where it is written.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tsun/brush/brush_params.h"
#include "tsun/output/colour.h"
#include "tsun/paper/paper_setup.h"
#include "tsun/picture/contour.h"
#include "tsun/picture/painting_mesh.h"
#include "tsun/picture/picture.h"
#include "tsun/picture/texture_strokes.h"

namespace tsun {

struct PaintingRegion {
  PictureStyle style = PictureStyle::HempFiber;
  Contour contour;
  PaintingMesh mesh;
  TextureParams2d params;
  BrushParams brush;
  Corners given;  // the corner points as the file gives them
};

struct OutlineSettings {
  bool enabled = true;
  double size = 2, pressure = 0.8, ink = 0.95, tension = 0;
  BrushParams brush;
};

struct PaintingFile {
  std::string file;
  Picture picture;
  PaperSetup paper;
  std::array<double, 3> ink_color{0.06, 0.055, 0.05};  // sRGB-encoded
  uint64_t seed = 1;
  OutlineSettings outline;
  std::vector<PaintingRegion> regions;
  std::string canonical_text;  // the file as read, for the header's hash
};

// Reads the file and its picture; bad input throws InputError at its line and column: an open
// or self-crossing contour, corner points outside the picture, a mesh that folds over, a
// length outside 1..10 and the like.
PaintingFile load_painting_file(const std::string& path, const ColourManager& colour);

// The parameters a region takes, for docs/paint2d.md and `tsun paint2d --help`.
std::string painting_reference_markdown();

}  // namespace tsun
