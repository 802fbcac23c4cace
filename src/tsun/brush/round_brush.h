// The provisional round brush: a disc of the stroke's width dragged along its spline, with a
// one-pixel soft edge. Every mark goes through a Brush; the hairy brush of thesis chapter 5
// takes this one's place behind the same interface.
#pragma once
#include <vector>

#include "tsun/brush/stroke.h"

namespace tsun {

// The ink one stroke lays down, over its bounding box on the canvas.
struct Mark {
  uint64_t stroke_id = 0;
  int layer = 0;
  int x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<float> ink;  // [0, 1], row-major over the box
};

class Brush {
 public:
  virtual ~Brush() = default;
  // The mark of one stroke on a canvas of the given size (clipped to it). Must be a pure
  // function of the stroke: marks are made in parallel.
  virtual Mark paint(const Stroke& stroke, int canvas_width, int canvas_height) const = 0;
};

class RoundBrush : public Brush {
 public:
  Mark paint(const Stroke& stroke, int canvas_width, int canvas_height) const override;
};

}  // namespace tsun
