#include <gtest/gtest.h>

#include "tsun/brush/cardinal_spline.h"
#include "tsun/brush/round_brush.h"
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

TEST(RoundBrush, MarkHasTheStrokesWidthAndNoGaps) {
  Stroke s;
  s.points = {{V2f(10, 20.5f), 6, 1}, {V2f(50, 20.5f), 6, 1}, {V2f(90, 20.5f), 6, 1}};
  Mark m = RoundBrush().paint(s, 100, 40);
  ASSERT_GT(m.width, 0);
  for (int x = 12; x <= 88; ++x) {
    double across = 0;
    for (int y = 0; y < m.height; ++y) across += m.ink[size_t(y) * m.width + (x - m.x0)];
    EXPECT_NEAR(across, 6.0, 0.6) << "column " << x;
  }
  for (float v : m.ink) EXPECT_LE(v, 1.0f);
  // Clipped to the canvas.
  Stroke off;
  off.points = {{V2f(-50, -50), 4, 1}, {V2f(-40, -50), 4, 1}};
  EXPECT_EQ(RoundBrush().paint(off, 100, 40).width, 0);
}

TEST(Canvas, LayersStaySeparateAndSumToTotalInk) {
  Canvas c(64, 32, {"outline", "hemp_fiber"});
  Stroke a, b;
  a.layer = 0;
  a.points = {{V2f(5, 10), 4, 0.8f}, {V2f(60, 10), 4, 0.8f}};
  b.layer = 1;
  b.points = {{V2f(30, 0), 8, 0.5f}, {V2f(30, 31), 8, 0.5f}};
  c.deposit({RoundBrush().paint(a, 64, 32), RoundBrush().paint(b, 64, 32)});
  Grid<float> total = c.total_ink();
  double ink0 = 0, ink1 = 0;
  for (size_t i = 0; i < total.size(); ++i) {
    EXPECT_FLOAT_EQ(total.data()[i], c.layer(0).data()[i] + c.layer(1).data()[i]);
    ink0 += c.layer(0).data()[i];
    ink1 += c.layer(1).data()[i];
  }
  EXPECT_GT(ink0, 0);
  EXPECT_GT(ink1, 0);
  EXPECT_FLOAT_EQ(c.layer(0).at(5 + 25, 30), 0.0f);  // the vertical stroke stayed in its layer
  EXPECT_GT(c.layer(1).at(30, 30), 0.4f);
}

}  // namespace
}  // namespace tsun
