// The measures of issue 15 (tests/support/mark_metrics.h) on pictures whose answers are known, so
// that a style test passing or failing says something about the style, not about the ruler.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mark_metrics.h"

namespace tsun::look {
namespace {

// A W x H picture: all terrain unless told, ink 0.
struct Picture {
  int W, H;
  std::vector<float> layer, depth;
  Picture(int w, int h) : W(w), H(h), layer(size_t(w) * h, 0.0f), depth(size_t(w) * h, 1.0f) {}
  float& at(int x, int y) { return layer[size_t(y) * W + x]; }
  void rect(int x0, int y0, int w, int h, float v = 1) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) at(x, y) = v;
  }
  // A bar of width w along the direction `deg` (from screen horizontal, y down), centred.
  void bar(double cx, double cy, double deg, double length, double w) {
    const double c = std::cos(deg * std::numbers::pi / 180),
                 s = std::sin(deg * std::numbers::pi / 180);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const double dx = x - cx, dy = y - cy;
        if (std::abs(dx * c + dy * s) <= length / 2 && std::abs(-dx * s + dy * c) <= w / 2)
          at(x, y) = 1;
      }
  }
  std::vector<Mark> marks(const MarkOptions& o = {}) const {
    return find_marks(layer, depth, W, H, o);
  }
  MarkMetrics measure(const MarkOptions& o = {}) const {
    return measure_marks(layer, depth, W, H, o);
  }
};

TEST(MarkMetrics, AHorizontalBarRunsAtZeroDegreesAndAVerticalOneAtNinety) {
  Picture h(300, 60);
  h.rect(50, 20, 200, 4);
  const std::vector<Mark> m = h.marks();
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].area, 800);
  EXPECT_EQ(m[0].boundary, 2 * (200 + 4));
  EXPECT_NEAR(m[0].direction, 0, 1e-9);
  EXPECT_NEAR(m[0].length, 200, 1e-9);
  EXPECT_GT(m[0].elongation, 100);

  Picture v(60, 300);
  v.rect(20, 50, 4, 200);
  const std::vector<Mark> u = v.marks();
  ASSERT_EQ(u.size(), 1u);
  EXPECT_NEAR(u[0].direction, 90, 1e-9);
  EXPECT_NEAR(u[0].length, 200, 1e-9);
  const MarkMetrics mh = h.measure(), mv = v.measure();
  EXPECT_EQ(mh.horizontal_share, 1.0);
  EXPECT_EQ(mh.vertical_share, 0.0);
  EXPECT_EQ(mv.horizontal_share, 0.0);
  EXPECT_EQ(mv.vertical_share, 1.0);
}

TEST(MarkMetrics, SlantedBarsReadTheirAngleWhicheverWayTheyLean) {
  for (double deg : {10.0, 30.0, 45.0, 60.0, 80.0}) {
    for (double sign : {1.0, -1.0}) {
      Picture p(300, 300);
      p.bar(150, 150, sign * deg, 200, 5);
      const std::vector<Mark> m = p.marks();
      ASSERT_EQ(m.size(), 1u) << deg;
      EXPECT_NEAR(m[0].direction, deg, 1.0) << sign * deg;
      EXPECT_NEAR(m[0].length, 200, 3) << sign * deg;
    }
  }
}

TEST(MarkMetrics, AWideBarIsAsWideAsItIs) {
  for (int w : {1, 2, 3, 5, 8, 12}) {
    Picture p(400, 60);
    p.rect(10, 20, 380, w);
    const MarkMetrics m = p.measure();
    ASSERT_EQ(m.marks, 1u);
    EXPECT_NEAR(m.layer_width, w, 0.05 * w) << w;
    EXPECT_NEAR(m.mean_width, w, 0.05 * w) << w;
    EXPECT_NEAR(m.median_aspect, 380.0 / w, 0.1 * 380 / w) << w;
  }
  // Two bars, 2 and 8 wide, of equal area: the area-weighted mean, the plain mean and the
  // layer-wide width (2 x all pixels / all edges) each as defined.
  Picture p(600, 60);
  p.rect(10, 10, 400, 2);
  p.rect(10, 30, 100, 8);
  const MarkMetrics m = p.measure();
  ASSERT_EQ(m.marks, 2u);
  const double a = 2.0 * 800 / (2 * 402), b = 2.0 * 800 / (2 * 108);
  EXPECT_NEAR(m.mean_width, (a * 800 + b * 800) / 1600, 1e-9);
  EXPECT_NEAR(m.mean_width_plain, (a + b) / 2, 1e-9);
  EXPECT_NEAR(m.layer_width, 2.0 * 1600 / (2 * 402 + 2 * 108), 1e-9);
}

TEST(MarkMetrics, MarksAreEightConnectedAboveTheThresholdAndOnTheTerrain) {
  Picture p(50, 50);
  for (int i = 0; i < 20; ++i) p.at(5 + i, 5 + i) = 1;  // a diagonal chain: one mark
  p.rect(30, 5, 10, 3, 0.1f);                           // at the threshold: not a mark
  p.rect(30, 20, 10, 3, 0.5f);                          // half on the paper
  for (int y = 0; y < 50; ++y)
    for (int x = 35; x < 50; ++x) p.depth[size_t(y) * 50 + x] = INFINITY;
  const std::vector<Mark> m = p.marks();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].area, 20);
  EXPECT_NEAR(m[0].direction, 45, 1e-6);
  EXPECT_EQ(m[1].area, 15);               // the part on the terrain
  EXPECT_EQ(m[1].boundary, 2 * (5 + 3));  // the terrain's edge bounds it too
  const MarkMetrics mm = p.measure();
  EXPECT_NEAR(mm.cover, 35.0 / (35 * 50), 1e-12);
}

TEST(MarkMetrics, DirectionsAreSharesOfMarksNotAnAverage) {
  // Half level dabs, half upright: "level on average" would pass; the shares say half and half.
  Picture p(400, 200);
  for (int i = 0; i < 10; ++i) p.rect(10 + 38 * i, 20, 12, 3);
  for (int i = 0; i < 10; ++i) p.rect(10 + 38 * i, 100, 3, 12);
  // Specks and round marks have no clear orientation and are not counted.
  for (int i = 0; i < 10; ++i) p.rect(10 + 38 * i, 160, 5, 5), p.at(20 + 38 * i, 190) = 1;
  const MarkMetrics m = p.measure();
  EXPECT_EQ(m.marks, 40u);
  EXPECT_EQ(m.counted, 30u);
  EXPECT_EQ(m.oriented, 20u);
  EXPECT_DOUBLE_EQ(m.horizontal_share, 0.5);
  EXPECT_DOUBLE_EQ(m.vertical_share, 0.5);
  // Dabs 30 degrees off horizontal are neither within 15 of horizontal nor within 30 of vertical.
  Picture q(400, 400);
  for (int i = 0; i < 4; ++i) q.bar(50 + 90 * i, 200, 30, 40, 4);
  const MarkMetrics mq = q.measure();
  EXPECT_EQ(mq.oriented, 4u);
  EXPECT_EQ(mq.horizontal_share, 0.0);
  EXPECT_EQ(mq.vertical_share, 0.0);
}

TEST(MarkMetrics, NearMarksAreThoseOnTheNearestTerrain) {
  Picture p(400, 100);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 400; ++x) p.depth[size_t(y) * 400 + x] = y < 50 ? 100.0f : 10.0f;
  for (int i = 0; i < 5; ++i) p.rect(10 + 70 * i, 10, 20, 3), p.rect(10 + 70 * i, 70, 60, 3);
  const MarkMetrics m = p.measure();
  EXPECT_EQ(m.near_counted, 5u);
  EXPECT_DOUBLE_EQ(m.median_near_length, 60);
  EXPECT_DOUBLE_EQ(m.median_length, 40);  // 20 and 60 five times each: between the middle two
  EXPECT_DOUBLE_EQ(m.near_length, 60);
  // Near specks (8 px) outnumber the near strokes: the plain median is theirs, the near ink's
  // length (by area) still the strokes'.
  for (int i = 0; i < 12; ++i) p.rect(5 + 30 * i, 90, 4, 2);
  const MarkMetrics s = p.measure();
  EXPECT_EQ(s.near_counted, 17u);
  EXPECT_DOUBLE_EQ(s.median_near_length, 4);
  EXPECT_DOUBLE_EQ(s.near_length, 60);
}

TEST(MarkMetrics, AConstantWashIsSmoothAndACheckerboardIsNot) {
  Picture flat(120, 80);
  flat.rect(0, 0, 120, 80, 0.4f);
  // The wash ends at the terrain's edge (paper beyond): that edge is not roughness.
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 120; ++x) flat.depth[size_t(y) * 120 + x] = INFINITY;
  EXPECT_NEAR(flat.measure().smoothness, 0, 1e-6);

  Picture ramp(120, 80);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 120; ++x) ramp.at(x, y) = 0.2f + 0.5f * x / 120;
  EXPECT_LT(ramp.measure().smoothness, 0.01);  // a gentle gradient is smooth too

  Picture checker(120, 80);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 120; ++x) checker.at(x, y) = float((x + y) % 2);
  EXPECT_GT(checker.measure().smoothness, 0.9);

  Picture speckle(120, 80);  // a grainy wash: +-20% noise on 0.4
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 120; ++x)
      speckle.at(x, y) = 0.4f * (1 + 0.1f * float((x * 7 + y * 13) % 5 - 2));
  EXPECT_GT(speckle.measure().smoothness, 0.04);
  EXPECT_TRUE(std::isnan(Picture(10, 10).measure().smoothness));  // no ink: nothing to judge
}

// A peak with steep sides (4 rows a column) on a plain; ink darkening with distance to the sky
// either in 2D or down each column only.
Picture peak(bool two_d) {
  const int W = 400, H = 300;
  Picture p(W, H);
  std::vector<int> top(W);
  for (int x = 0; x < W; ++x) top[x] = std::min(250, 40 + 4 * std::abs(x - 200));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (y < top[x]) {
        p.depth[size_t(y) * W + x] = INFINITY;
        continue;
      }
      double d = y - top[x] + 1;  // down the column
      if (two_d)
        for (int c = std::max(0, x - 60); c < std::min(W, x + 61); ++c)
          d = std::min(d, std::hypot(double(c - x), double(std::max(0, y - top[c] + 1))));
      p.at(x, y) = float(0.02 + 0.9 * std::exp(-d / 10));
    }
  return p;
}

TEST(MarkMetrics, DarkestAtTheSilhouetteOnSteepSidesToo) {
  const Silhouette two_d = peak(true).measure().silhouette;
  const Silhouette column = peak(false).measure().silhouette;
  EXPECT_EQ(two_d.band, 6);  // 300 lines / 54
  EXPECT_GT(two_d.steep_near_pixels, 500u);
  EXPECT_GT(two_d.ratio, 3);
  EXPECT_GT(two_d.steep_ratio, 3);
  // Darkened in 2D, the steep sides are as dark near the sky as the rest of the contour; darkened
  // only down each column, the inside of a steep side is pale though near the sky.
  EXPECT_NEAR(two_d.steep_to_level, 1, 0.1);
  EXPECT_LT(column.steep_to_level, 0.8);
  EXPECT_LT(column.steep_near, two_d.steep_near * 0.8);
  // A wash darkest at the foot reads the other way.
  Picture foot(400, 300);
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 400; ++x) foot.at(x, y) = float(y) / 300;
  for (int x = 0; x < 400; ++x) foot.depth[x] = INFINITY;  // a sky row along the top
  const Silhouette f = foot.measure().silhouette;
  EXPECT_LT(f.ratio, 1);
}

TEST(MarkMetrics, TheSilhouetteIsTheFormsOwnNotANearerRidgesBelowIt) {
  // A far range (depth 100) with the sky above, its wash darkest at the top; 12 px below the sky
  // a nearer ridge (depth 10) begins, dark: it is not the far range's "farther down".
  Picture p(300, 200);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 300; ++x) {
      const size_t i = size_t(y) * 300 + x;
      if (y < 40)
        p.depth[i] = INFINITY;
      else if (y < 52)
        p.depth[i] = 100, p.layer[i] = float(0.1 + 0.5 * std::exp(-(y - 40) / 10.0));
      else
        p.depth[i] = 10, p.layer[i] = 0.9f;
    }
  const Silhouette s = p.measure().silhouette;
  EXPECT_EQ(s.band, 4);
  EXPECT_EQ(s.far_pixels, size_t(300 * 4));  // rows 48 to 51: d from 9 to 12
  EXPECT_GT(s.ratio, 1.5);
}

TEST(MarkMetrics, JsonHasEveryFigureAndNullForNothingToMeasure) {
  Picture p(20, 20);
  const std::string j = marks_json(p.measure());
  for (const char* key : {"\"cover\": 0", "\"layer_width\": null", "\"horizontal_share\": null",
                          "\"smoothness\": null", "\"silhouette\": {"})
    EXPECT_NE(j.find(key), std::string::npos) << key << " in " << j;
}

}  // namespace
}  // namespace tsun::look
