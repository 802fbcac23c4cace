// The shape of a blot of ink: what `tsun drop` reports and the diffusion tests check.
#pragma once
#include "tsun/core/grid.h"

namespace tsun {

struct Blot {
  double area = 0;       // papels at or above the threshold
  double radius = 0;     // of the circle with that area: the spread radius
  double aspect = 1;     // the long axis over the short (from the second moments)
  double perimeter = 0;  // papel edges between the blot and the rest
  double roughness = 1;  // perimeter over a smooth round blot's of the same area (8 r)
  // The blot's outline alone, its holes filled: its length and its roughness, how feathered
  // its edge is whatever happens inside it.
  double outline = 0, outline_roughness = 1;
  double holes = 0;  // papels below the threshold enclosed by the blot
  double total = 0;  // sum of the grid over the blot
};

Blot measure_blot(const Grid<float>& density, float threshold);

}  // namespace tsun
