// A stroke: what a style (or a strokes file) asks the brush to paint. Control points in pixels,
// with the contact ellipse's semi-axes, the pressure and the ink tone there; the brush's centre
// follows a Cardinal spline through them (thesis 5.1.1).
#pragma once
#include <cstdint>
#include <vector>

#include "tsun/brush/brush_params.h"
#include "tsun/core/math.h"

namespace tsun {

// Vertical: brush upright, tip in the middle of the stroke, pressure per control point (5.2).
// Slanted: brush tipped, point on one edge, pressure from eqs. 5.7 and 5.8 (5.3).
enum class Technique { Vertical, Slanted };

struct StrokePoint {
  V2f position;        // pixels, y down
  float a = 1;         // short semi-axis A of the contact ellipse, along the motion, pixels
  float b = 1;         // long semi-axis B, across the motion: the stroke is 2B wide
  float pressure = 1;  // P in [0, 1] (vertical strokes)
  float ink = 1;       // ink tone the brush carries there, [0, 1] (1 = full black)
  // The stroke's own length parameter here: 0 where the brush first touches, 1 where it would
  // have run out of ink. A style sets it from the streamline (a stretch clipped by the frame
  // keeps its values, so flying white stays put); negative (or not finite) at any point: the
  // arc length of the path over its length.
  float along = -1;
};

// Ink tone at a luminance (terrain) or lightness (picture): `ink` where it is black,
// `ink * light_ink` where it is white (thesis 6.2, 7.1).
inline float tone(float ink, float luminance, float light_ink = 0.3f) {
  return ink * (light_ink + (1 - light_ink) * (1 - luminance));
}

struct Stroke {
  uint64_t id = 0;  // stable across frames: keys the brush's random numbers
  int layer = 0;    // which canvas layer receives the ink
  Technique technique = Technique::Vertical;
  std::vector<StrokePoint> points;
  float tension = 0;   // Cardinal spline tension t (Fig 5.5: 0.2 hard rock, -0.5 soft)
  uint32_t start = 0;  // the diffusion step its first segment reaches the paper (4.4.1)
  // All of it reaches the paper at `start`, not segment by segment along its path (a wash laid
  // in one sweep, so its far end does not diffuse for fewer steps than its near end).
  bool at_once = false;
  BrushParams brush;
};

}  // namespace tsun
