// The parameters of the hairy brush (thesis 5.1-5.3), declared once: the scene reader, the
// strokes file, the presets in config/brushes/ and `tsun brushes` all read this table.
// Ink effects use the units of thesis Table 5.1: rho, delta-d and mu in grey levels (0-255).
#pragma once
#include <vector>

#include "tsun/core/params.h"
#include "tsun/core/presets.h"

namespace tsun {

enum class TipSide { Left, Right };  // seen along the direction of motion

struct BrushParams {
  // Bristle layout, eq. 5.1: radii every base_angle degrees, bristles_per_radius on each.
  float base_angle = 36;
  int bristles_per_radius = 4;
  // Ink effects, 5.1.2.
  float ink_decreasing = 0.3f;  // lambda1: fraction of the ink used up from start to end
  float soaking = 0.3f;         // lambda2: concentration drop across the contact region
  float material = 8;           // rho: spread of each bristle's ink offset (grey levels)
  float dry_out = 30;           // delta-d: dryness (grey levels): how often bristles run dry
  float wetness = 150;          // mu: water in the brush (grey levels); dry = rough
  float gap_length = 0.2f;      // flying white: a dry streak's length, share of the stroke (5.3.2)
  float coarseness = 0.1f;      // share of coarse carbon particles: how coarsely ink was ground
  // Slanted stroke, 5.3: pressure = K1 P1 + K2 P2 + K3 P3 (eqs. 5.7, 5.8).
  TipSide tip = TipSide::Left;
  float k1 = 1, k2 = 0, k3 = 0;
  float a1 = 0, b1 = 6, c1 = 0.5f;
  float a3 = 0, b3 = 6, c3 = 0.5f;

  int bristle_count() const;
};

const std::vector<ParamDecl>& brush_param_decls();

// Brush presets live in config/brushes/.
PresetKind brush_presets();

// From a ParamSet holding every declared brush parameter.
BrushParams brush_params_from(const ParamSet& set);

}  // namespace tsun
