// The strokes per style as --stats reports them: count, median length and width in pixels.
#include <gtest/gtest.h>

#include <cmath>

#include "tsun/render/frame.h"

namespace tsun {
namespace {

Stroke polyline(std::vector<V2f> points, std::vector<float> b) {
  Stroke s;
  for (size_t i = 0; i < points.size(); ++i) {
    StrokePoint p;
    p.position = points[i];
    p.b = b[i];
    s.points.push_back(p);
  }
  return s;
}

TEST(StrokeSizes, ArcLengthOfTheControlPolylineAndTwiceTheMedianLongSemiAxis) {
  std::vector<Stroke> strokes;
  // 3-4-5: a bent stroke 5 + 5 long, b 1, 2, 9: 4 wide (the median b, not the mean).
  strokes.push_back(polyline({V2f(0, 0), V2f(3, 4), V2f(6, 0)}, {1, 2, 9}));
  strokes.push_back(polyline({V2f(0, 0), V2f(20, 0)}, {3, 3}));  // 20 long, 6 wide
  strokes.push_back(polyline({V2f(5, 5), V2f(5, 7), V2f(5, 8)}, {0.5f, 0.5f, 0.5f}));  // 3, 1
  const StrokeSizes s = stroke_sizes(strokes);
  EXPECT_EQ(s.strokes, 3);
  EXPECT_NEAR(s.median_length, 10, 1e-5);
  EXPECT_NEAR(s.median_width, 4, 1e-5);
  // An even count: the mean of the middle two.
  strokes.push_back(polyline({V2f(0, 0), V2f(0, 30)}, {5, 5}));  // 30, 10
  const StrokeSizes e = stroke_sizes(strokes);
  EXPECT_EQ(e.strokes, 4);
  EXPECT_NEAR(e.median_length, 15, 1e-5);
  EXPECT_NEAR(e.median_width, 5, 1e-5);
  // None: nothing to take a median of.
  const StrokeSizes none = stroke_sizes({});
  EXPECT_EQ(none.strokes, 0);
  EXPECT_TRUE(std::isnan(none.median_length));
  EXPECT_TRUE(std::isnan(none.median_width));
}

}  // namespace
}  // namespace tsun
