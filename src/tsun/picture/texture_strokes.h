// Texture strokes on a picture (thesis 6.2-6.5): knots scattered in a region's painting mesh,
// denser where the picture is dark, each making one stroke or two crossing at it, oriented by
// the crossing angles, as long as a number of the mesh's rows, their control points perturbed.
#pragma once
#include <cstdint>
#include <vector>

#include "tsun/brush/stroke.h"
#include "tsun/core/grid.h"
#include "tsun/core/params.h"
#include "tsun/picture/contour.h"
#include "tsun/picture/painting_mesh.h"

namespace tsun {

enum class PictureStyle { HempFiber, AxeCut };

struct TextureParams2d {
  double exclusive_radius = 8;        // a knot's exclusive radius on black, pixels
  double exclusive_radius_lit = 20;   // ... and on white
  double length = 5;                  // average stroke length, in rows of the mesh (1..10)
  double alpha = 75;                  // degrees from the mesh's x axis to the primary stroke
  double beta = 30;                   // degrees from the primary stroke to the secondary
  double crossing = 0.5;              // share of the knots that make two strokes
  double perturb = 2;                 // control points move up to this, pixels
  double size = 2.5;                  // the brush's semi-axis B, pixels
  double pressure = 0.6;              // at the turning points (vertical brush)
  double tension = 0.2;               // Cardinal spline t
  double ink = 0.9, light_ink = 0.3;  // tone on black, and on white as a fraction of it
};

// The declarations (with this style's defaults) and their values.
std::vector<ParamDecl> texture_param_decls_2d(PictureStyle style);
TextureParams2d texture_params_2d_from(const ParamSet& p);

struct Knot {
  V2d position;  // pixels
  V2d uv;        // in the painting mesh
};

// Dart throwing: candidates in a fixed random order, each kept unless it falls within the
// exclusive radius of a knot kept before (the larger of the two radii, set by the picture's
// lightness at each). Only points inside both the contour and the mesh.
std::vector<Knot> place_knots(const Contour& contour, const PaintingMesh& mesh,
                              const Grid<float>& lightness, const TextureParams2d& p,
                              uint64_t seed);

struct TextureStroke {
  Stroke stroke;
  size_t knot;     // index into the knots
  bool secondary;  // the second stroke of a crossing pair
  int rows;        // rows of the mesh it was made to span
};

// The strokes of a region's knots. Ids are `id_base` + 2 x knot (+ 1 for the secondary).
std::vector<TextureStroke> knot_strokes(const Contour& contour, const PaintingMesh& mesh,
                                        const std::vector<Knot>& knots,
                                        const Grid<float>& lightness, const TextureParams2d& p,
                                        PictureStyle style, const BrushParams& brush, int layer,
                                        uint64_t seed, uint64_t id_base);

}  // namespace tsun
