// A stroke: what a style asks the brush to paint. Control points in pixels, with the width and
// ink the brush should have there; the brush draws a Cardinal spline through them.
#pragma once
#include <cstdint>
#include <vector>

#include "tsun/core/math.h"

namespace tsun {

struct StrokePoint {
  V2f position;     // pixels
  float width = 1;  // full width of the mark, pixels
  float ink = 1;    // ink density the brush lays there, [0, 1]
};

struct Stroke {
  uint64_t id = 0;  // stable across frames: keys the brush's random numbers
  int layer = 0;    // which canvas layer receives the ink
  std::vector<StrokePoint> points;
  float tension = 0;  // Cardinal spline tension t (thesis Fig 5.5: 0.2 hard rock, -0.5 soft)
};

}  // namespace tsun
