// A rock's contour in a picture (thesis 6.1): a closed Cardinal path through control points,
// sampled to a polygon for inside tests, crossings and positions along it.
#pragma once
#include <optional>
#include <utility>
#include <vector>

#include "tsun/core/math.h"

namespace tsun {

class Contour {
 public:
  // `control`: at least three points, the path closing from the last back to the first.
  Contour(std::vector<V2d> control, double tension);

  const std::vector<V2d>& control() const { return control_; }
  double tension() const { return tension_; }
  const std::vector<V2d>& polygon() const { return polygon_; }  // closed implicitly

  bool contains(const V2d& p) const;  // even-odd rule
  double length() const { return arc_.back(); }
  V2d at(double arc) const;  // the point `arc` along the path from control point 0
  // Where the segment from a to b crosses the path: (share along a->b, arc along the path).
  std::vector<std::pair<double, double>> crossings(const V2d& a, const V2d& b) const;
  // The first two sampled edges that cross each other, if the path crosses itself.
  std::optional<std::pair<size_t, size_t>> self_crossing() const;
  // Which control point's span edge `edge` of the polygon lies on.
  size_t span_of_edge(size_t edge) const { return edge / kSamplesPerSpan; }

 private:
  static constexpr int kSamplesPerSpan = 24;
  std::vector<V2d> control_;
  double tension_;
  std::vector<V2d> polygon_;
  std::vector<double> arc_;  // arc length at each polygon vertex, and the whole length last
};

}  // namespace tsun
