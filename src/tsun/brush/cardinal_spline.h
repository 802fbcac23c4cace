// Cardinal splines (thesis 5.1.1, 7.3.4): an interpolating cubic through every control point,
// with tangent (1 - t) / 2 * (P[i+1] - P[i-1]); t = 0 is Catmull-Rom, larger t is tighter.
#pragma once
#include <vector>

#include "tsun/core/math.h"

namespace tsun {

// The point at parameter u in [0, 1] of the segment from points[i] to points[i + 1].
// End segments repeat their end point as the missing neighbour.
V2f cardinal_point(const std::vector<V2f>& points, size_t i, float u, float tension);

// Samples the whole spline so that no two consecutive samples are more than max_step apart.
// Returns samples with, for each, the segment index plus the parameter within it.
struct SplineSample {
  V2f position;
  float segment_position;  // i + u
};
std::vector<SplineSample> sample_cardinal(const std::vector<V2f>& points, float tension,
                                          float max_step);

}  // namespace tsun
