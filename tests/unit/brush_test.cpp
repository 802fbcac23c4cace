#include <gtest/gtest.h>

#include "tsun/brush/cardinal_spline.h"
#include "tsun/brush/hairy_brush.h"
#include "tsun/paper/canvas.h"

namespace tsun {
namespace {

TEST(CardinalSpline, InterpolatesControlPointsAndTensionOneIsStraight) {
  std::vector<V2f> p{V2f(0, 0), V2f(10, 5), V2f(20, -3), V2f(30, 0)};
  for (float t : {-0.5f, 0.0f, 0.2f})
    for (size_t i = 0; i + 1 < p.size(); ++i) {
      EXPECT_NEAR((cardinal_point(p, i, 0, t) - p[i]).length(), 0, 1e-5);
      EXPECT_NEAR((cardinal_point(p, i, 1, t) - p[i + 1]).length(), 0, 1e-5);
    }
  // Tension 1: zero tangents, every segment on its chord.
  V2f mid = cardinal_point(p, 1, 0.5f, 1.0f);
  EXPECT_NEAR((mid - (p[1] + p[2]) * 0.5f).length(), 0, 1e-5);
  // A slacker curve (smaller t) strays further from the chord.
  // (At the midpoint the curve is off its chord by (1 - t) / 16 * |P3 - P2 - P1 + P0|.)
  V2f slack = cardinal_point(p, 1, 0.5f, -0.5f), tight = cardinal_point(p, 1, 0.5f, 0.5f);
  V2f chord = (p[1] + p[2]) * 0.5f;
  EXPECT_GT((slack - chord).length(), (tight - chord).length());
  auto samples = sample_cardinal(p, 0, 0.5f);
  for (size_t i = 1; i < samples.size(); ++i)
    EXPECT_LE((samples[i].position - samples[i - 1].position).length(), 0.5f);
}

}  // namespace
}  // namespace tsun
