// The bristles of the contact region and the two pressure laws (thesis 5.1, 5.2, 5.3.1).
#pragma once
#include <vector>

#include "tsun/brush/brush_params.h"

namespace tsun {

// A bristle in the unit contact ellipse, in the frame that turns with the motion (eq. 5.4):
// along = d cos(theta) (times the short semi-axis A), across = d sin(theta) (times B, positive
// to the left of the motion).
struct BristleSite {
  float along = 0;
  float across = 0;
};

// Eq. 5.1: radii every base_angle degrees from the direction of motion, bristles at distances
// 1/n, 2/n ... 1 along each.
std::vector<BristleSite> bristle_sites(float base_angle_degrees, int bristles_per_radius);

// Eq. 5.6, the share of its ink a bristle gives under pressure P, is worked out where the brush
// paints, in sum_bristles() (bristle_sums.h).

// Eqs. 5.7 and 5.8: the slanted stroke's pressure at u in [0, 1] along its length, clamped to
// [0, 1]; zero at both ends.
float slanted_pressure(const BrushParams& brush, float u);

}  // namespace tsun
