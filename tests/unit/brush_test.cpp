// The hairy brush (thesis chapter 5), checked by properties: geometry against the spline and
// the axes, the pressure laws, dry-out bounds, monotonicity, determinism.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>

#include "tsun/brush/bristle_sums.h"
#include "tsun/brush/bristles.h"
#include "tsun/brush/cardinal_spline.h"
#include "tsun/brush/hairy_brush.h"
#include "tsun/core/random.h"
#include "tsun/paper/canvas.h"

namespace tsun {
namespace {

// A brush with every ink effect off: ink is exactly the geometry.
BrushParams clean_brush() {
  BrushParams b;
  b.ink_decreasing = b.soaking = b.material = b.dry_out = 0;
  return b;
}

Stroke stroke_through(std::vector<V2f> points, float a, float b, float pressure = 1,
                      BrushParams brush = clean_brush()) {
  Stroke s;
  s.brush = brush;
  for (V2f p : points) s.points.push_back({p, a, b, pressure, 1});
  return s;
}

Canvas paint(const std::vector<Stroke>& strokes, int W, int H, uint64_t seed = 1) {
  Canvas c(W, H, {"strokes"});
  paint_strokes(strokes, seed, c);
  return c;
}

// Pixels of column x (or row y) at or above half the largest ink there.
int painted_run(const Grid<float>& ink, int fixed, bool column) {
  const int n = column ? ink.height() : ink.width();
  float top = 0;
  for (int i = 0; i < n; ++i) top = std::max(top, column ? ink.at(fixed, i) : ink.at(i, fixed));
  int count = 0;
  for (int i = 0; i < n; ++i) count += (column ? ink.at(fixed, i) : ink.at(i, fixed)) >= top / 2;
  return top > 0 ? count : 0;
}

TEST(Bristles, LayoutFollowsEquation51) {
  auto sites = bristle_sites(36, 4);
  EXPECT_EQ(sites.size(), 40u);
  for (const auto& s : sites) EXPECT_LE(std::hypot(s.along, s.across), 1.0f + 1e-6f);
  EXPECT_EQ(bristle_sites(10, 8).size(), 36u * 8);
  BrushParams b;
  b.base_angle = 20, b.bristles_per_radius = 5;
  EXPECT_EQ(b.bristle_count(), 90);
}

TEST(Bristles, PressureWeightIsEquation56) {
  EXPECT_FLOAT_EQ(pressure_weight(0, 0.6f), 1);        // the tip gives all its ink
  EXPECT_FLOAT_EQ(pressure_weight(0.3f, 0.6f), 0.8f);  // (0.3 / 0.6)(0.6 - 1) + 1
  EXPECT_NEAR(pressure_weight(0.5999f, 0.6f), 0.6f, 1e-3);
  EXPECT_EQ(pressure_weight(0.6f, 0.6f), 0);  // at and past f = P: not touching
  EXPECT_EQ(pressure_weight(0.9f, 0.6f), 0);
  EXPECT_FLOAT_EQ(pressure_weight(0.7f, 1), 1);  // full pressure: every bristle gives all
}

TEST(Bristles, SlantedPressureIsZeroAtBothEndsAndCombinesByEquation58) {
  BrushParams b;
  for (float u = 0; u <= 1.0001f; u += 0.01f) {
    float p = slanted_pressure(b, u);
    EXPECT_GE(p, 0);
    EXPECT_LE(p, 1);
  }
  EXPECT_EQ(slanted_pressure(b, 0), 0);
  EXPECT_EQ(slanted_pressure(b, 1), 0);
  b.k1 = 0, b.k2 = 4, b.k3 = 0;  // 4 P2 = 4u(1 - u)
  EXPECT_FLOAT_EQ(slanted_pressure(b, 0.5f), 1);
  EXPECT_FLOAT_EQ(slanted_pressure(b, 0.25f), 0.75f);
  b.k1 = 0.5f, b.k2 = 0, b.k3 = 0.5f, b.a1 = 1, b.b1 = 2, b.c1 = 3, b.a3 = 3, b.b3 = 2, b.c3 = 1;
  float u = 0.3f, v = 0.7f;
  EXPECT_NEAR(slanted_pressure(b, u),
              0.5f * u * v * (v * v + 2 * v + 3) + 0.5f * u * v * (3 * u * u + 2 * u + 1), 1e-6);
}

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
  V2f slack = cardinal_point(p, 1, 0.5f, -0.5f), tight = cardinal_point(p, 1, 0.5f, 0.5f);
  V2f chord = (p[1] + p[2]) * 0.5f;
  EXPECT_GT((slack - chord).length(), (tight - chord).length());
  auto samples = sample_cardinal(p, 0, 0.5f);
  for (size_t i = 1; i < samples.size(); ++i)
    EXPECT_LE((samples[i].position - samples[i - 1].position).length(), 0.5f);
}

TEST(CardinalSpline, TensionZeroIsCatmullRom) {
  std::vector<V2f> p{V2f(0, 0), V2f(10, 5), V2f(20, -3), V2f(30, 0)};
  for (float u : {0.1f, 0.5f, 0.8f}) {
    // Catmull-Rom in its usual matrix form.
    V2f cr = (p[1] * 2 + (p[2] - p[0]) * u + (p[0] * 2 - p[1] * 5 + p[2] * 4 - p[3]) * u * u +
              (p[1] * 3 - p[0] - p[2] * 3 + p[3]) * u * u * u) *
             0.5f;
    EXPECT_NEAR((cardinal_point(p, 1, u, 0) - cr).length(), 0, 1e-4) << u;
  }
}

TEST(HairyBrush, PaintedPathFollowsTheSplineForEachTension) {
  std::vector<V2f> control{V2f(20, 60), V2f(80, 35), V2f(140, 85), V2f(200, 40), V2f(260, 60)};
  std::vector<float> centre_t0;
  for (float tension : {0.0f, 0.5f}) {
    Stroke s = stroke_through(control, 1.5f, 2.5f);
    s.tension = tension;
    Canvas c = paint({s}, 280, 120);
    auto samples = sample_cardinal(control, tension, 0.05f);
    for (int x = 40; x <= 240; x += 10) {
      double sum = 0, moment = 0;
      for (int y = 0; y < 120; ++y)
        sum += c.layer(0).at(x, y), moment += c.layer(0).at(x, y) * (y + 0.5);
      ASSERT_GT(sum, 0) << "column " << x;
      // The spline's height at this column's centre.
      float best = 1e9f, spline_y = 0;
      for (const auto& smp : samples)
        if (std::abs(smp.position.x - (x + 0.5f)) < best)
          best = std::abs(smp.position.x - (x + 0.5f)), spline_y = smp.position.y;
      EXPECT_NEAR(moment / sum, spline_y, 0.5) << "tension " << tension << " column " << x;
      if (tension == 0) centre_t0.push_back(float(moment / sum));
    }
  }
  // And tension changes the painted path: 0.5 is tighter than Catmull-Rom.
  Stroke tight = stroke_through(control, 1.5f, 2.5f);
  tight.tension = 0.5f;
  Canvas c = paint({tight}, 280, 120);
  float most = 0;
  for (size_t i = 0; i < centre_t0.size(); ++i) {
    int x = 40 + int(i) * 10;
    double sum = 0, moment = 0;
    for (int y = 0; y < 120; ++y)
      sum += c.layer(0).at(x, y), moment += c.layer(0).at(x, y) * (y + 0.5);
    most = std::max(most, std::abs(float(moment / sum) - centre_t0[i]));
  }
  EXPECT_GT(most, 1.0f);
}

TEST(HairyBrush, WidthAtEachControlPointIsTwiceTheLongAxis) {
  // Along y = 50 exactly, so the stroke is symmetric about a row boundary.
  Stroke s = stroke_through({V2f(20, 50), V2f(100, 50), V2f(180, 50)}, 2, 1);
  s.points[0].b = 3, s.points[1].b = 8, s.points[2].b = 5;
  Canvas c = paint({s}, 200, 100);
  EXPECT_NEAR(painted_run(c.layer(0), 20, true), 6, 1);
  EXPECT_NEAR(painted_run(c.layer(0), 100, true), 16, 1);
  EXPECT_NEAR(painted_run(c.layer(0), 179, true), 10, 1);
  // In between, the axis is interpolated: wider than the narrower end, narrower than the wider.
  int between = painted_run(c.layer(0), 140, true);
  EXPECT_GT(between, 10);
  EXPECT_LT(between, 16);
}

TEST(HairyBrush, FootprintTurnsWithTheTangentAtARightAngle) {
  // Short axis 1.5 along the motion, long axis 6 across: if the ellipse did not turn, the
  // vertical leg would be 3 pixels wide instead of 12.
  Stroke s = stroke_through({V2f(20, 20), V2f(60, 20), V2f(100, 20), V2f(100, 60), V2f(100, 100)},
                            1.5f, 6);
  s.tension = 0.5f;
  Canvas c = paint({s}, 130, 130);
  EXPECT_NEAR(painted_run(c.layer(0), 45, true), 12, 1);   // across the horizontal leg
  EXPECT_NEAR(painted_run(c.layer(0), 80, false), 12, 1);  // across the vertical leg
  // No gap around the turn: the centre line is inked all the way.
  std::vector<V2f> control;
  for (const auto& p : s.points) control.push_back(p.position);
  for (const auto& smp : sample_cardinal(control, s.tension, 0.25f)) {
    if ((smp.position - control.front()).length() < 2 ||
        (smp.position - control.back()).length() < 2)
      continue;  // the caps
    EXPECT_GT(c.layer(0).at(int(smp.position.x), int(smp.position.y)), 0.5f)
        << smp.position.x << "," << smp.position.y;
  }
}

TEST(HairyBrush, NoGapAtAnyWidthOrSpacingOfControlPoints) {
  for (float b : {0.5f, 1.0f, 3.0f, 20.0f})
    for (float spacing : {2.0f, 30.0f, 300.0f}) {
      std::vector<V2f> control;
      for (float x = 30; x <= 330.01f; x += spacing) control.push_back(V2f(x, 80 + 0.1f * x));
      Stroke s = stroke_through(control, std::max(0.5f, b / 2), b);
      Canvas c = paint({s}, 360, 160);
      for (const auto& smp : sample_cardinal(control, 0, 0.25f)) {
        // The last pixel past each end is the ellipse's cap, partly covered.
        if ((smp.position - control.front()).length() < 1 ||
            (smp.position - control.back()).length() < 1)
          continue;
        float ink = c.layer(0).at(int(smp.position.x), int(smp.position.y));
        EXPECT_GT(ink, b >= 1 ? 0.3f : 0.0f) << "b " << b << " spacing " << spacing << " at "
                                             << smp.position.x << "," << smp.position.y;
      }
    }
}

TEST(HairyBrush, SlantedStrokeLaysNoInkAtItsEndsAndGrowsFromItsTip) {
  BrushParams brush = clean_brush();
  brush.k1 = 0, brush.k2 = 4, brush.k3 = 0;  // pressure 4u(1 - u): 1 in the middle
  Stroke s = stroke_through({V2f(20, 50), V2f(120, 50), V2f(220, 50)}, 4, 10, 1, brush);
  s.technique = Technique::Slanted;
  Canvas c = paint({s}, 240, 100);
  const Grid<float>& ink = c.layer(0);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 240; ++x) {
      V2f centre(x + 0.5f, y + 0.5f);
      bool near_end =
          (centre - V2f(20, 50)).length() < 1.5f || (centre - V2f(220, 50)).length() < 1.5f;
      if (near_end || x < 19 || x > 220) EXPECT_EQ(ink.at(x, y), 0) << x << "," << y;
    }
  // Full pressure in the middle: the whole width 2B.
  EXPECT_NEAR(painted_run(ink, 120, true), 20, 1);
  // At u = 0.1 (P = 0.36) only the part nearest the tip (left of the motion: up) touches.
  EXPECT_GT(ink.at(40, 41), 0.3f);
  EXPECT_EQ(ink.at(40, 58), 0);
  EXPECT_NEAR(painted_run(ink, 40, true), 2 * 10 * 0.36f, 1.5);
  // The right-hand tip mirrors it.
  s.brush.tip = TipSide::Right;
  Canvas r = paint({s}, 240, 100);
  EXPECT_EQ(r.layer(0).at(40, 41), 0);
  EXPECT_GT(r.layer(0).at(40, 58), 0.3f);
}

// Fraction of the pixels well inside a straight horizontal stroke that got ink.
double inside_coverage(const Grid<float>& ink, int x0, int x1, int y0, int y1) {
  int inked = 0, all = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) ++all, inked += ink.at(x, y) > 0.05f;
  return double(inked) / all;
}

TEST(HairyBrush, DrierBrushCoversLessOfItsPath) {
  BrushParams wet;
  wet.ink_decreasing = 0.5f, wet.soaking = 0.4f, wet.material = 8, wet.max_gap = 6;
  BrushParams dry = wet;
  wet.dry_out = 20, wet.wetness = 200;
  dry.dry_out = 150, dry.wetness = 40;
  Stroke w = stroke_through({V2f(20, 40), V2f(220, 40), V2f(420, 40)}, 3, 8, 1, wet);
  Stroke d = w;
  d.brush = dry;
  double cw = inside_coverage(paint({w}, 440, 80).layer(0), 30, 410, 33, 47);
  double cd = inside_coverage(paint({d}, 440, 80).layer(0), 30, 410, 33, 47);
  EXPECT_LT(cd, cw);
  EXPECT_LT(cd, 0.99);
}

TEST(HairyBrush, DryOutGapsNeverExceedTheMaximumGap) {
  BrushParams dry;
  dry.ink_decreasing = 0.3f, dry.soaking = 0.3f, dry.material = 0;  // every bristle keeps ink
  dry.dry_out = 255, dry.wetness = 0, dry.max_gap = 5;
  dry.base_angle = 60, dry.bristles_per_radius = 2;  // few bristles: each gap shows
  int gaps = 0;
  for (uint64_t id = 0; id < 8; ++id) {
    Stroke s = stroke_through({V2f(10, 40), V2f(160, 40), V2f(310, 40)}, 3, 8, 1, dry);
    s.id = id;
    Canvas c = paint({s}, 320, 80);
    // Along each bristle track (a row this few-bristled brush inks at all), the bare runs
    // between inked pixels.
    for (int y = 32; y < 48; ++y) {
      int run = 0, longest = 0, inked = 0;
      for (int x = 16; x < 304; ++x) {
        if (c.layer(0).at(x, y) > 0) {
          if (inked) longest = std::max(longest, run), gaps += run > 0;
          run = 0, ++inked;
        } else {
          ++run;
        }
      }
      if (inked < 100) continue;  // between tracks: a dry brush's streak, not a gap
      EXPECT_LE(longest, 5) << "stroke " << id << " row " << y;
    }
  }
  EXPECT_GT(gaps, 0);  // the brush did run dry
}

TEST(HairyBrush, MorePressureNeverLaysLessInk) {
  BrushParams brush;  // every ink effect on, gaps included
  brush.dry_out = 80, brush.wetness = 90;
  std::vector<float> previous;
  double previous_total = -1;
  for (float pressure : {0.05f, 0.1f, 0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) {
    Stroke s = stroke_through({V2f(20, 50), V2f(90, 30), V2f(160, 60), V2f(230, 45)}, 4, 9,
                              pressure, brush);
    s.id = 7;
    Canvas c = paint({s}, 250, 100);
    const Grid<float>& ink = c.layer(0);
    double total = 0;
    for (size_t i = 0; i < ink.size(); ++i) {
      total += ink.data()[i];
      if (!previous.empty())
        ASSERT_GE(ink.data()[i], previous[i] - 1e-6f) << "pressure " << pressure;
    }
    EXPECT_GT(total, previous_total);
    previous.assign(ink.data(), ink.data() + ink.size());
    previous_total = total;
  }
}

std::vector<Stroke> random_strokes(int count, int W, int H) {
  std::vector<Stroke> out;
  for (int i = 0; i < count; ++i) {
    auto u = [&](int k) { return float(random_uniform({99, uint64_t(i), uint64_t(k)})); };
    Stroke s;
    s.id = uint64_t(i);
    s.layer = i % 2;
    s.technique = i % 3 == 0 ? Technique::Slanted : Technique::Vertical;
    s.brush.dry_out = 100 * u(0);
    s.brush.wetness = 60 + 150 * u(1);
    V2f p(W * u(2), H * u(3));
    for (int k = 0; k < 4; ++k) {
      s.points.push_back(
          {p, 1 + 3 * u(10 + k), 1 + 10 * u(20 + k), u(30 + k), 0.5f + 0.5f * u(40 + k)});
      p += V2f(60 * u(50 + k) - 30, 60 * u(60 + k) - 30);
    }
    out.push_back(s);
  }
  return out;
}

TEST(HairyBrush, SamePixelsForOneAndTwoThreads) {
  auto strokes = random_strokes(300, 400, 300);
  auto run = [&](int threads) {
    Canvas c(400, 300, {"a", "b"});
    tbb::task_arena(threads).execute([&] { paint_strokes(strokes, 5, c); });
    return c;
  };
  Canvas one = run(1), two = run(2);
  for (int l = 0; l < 2; ++l)
    EXPECT_EQ(std::memcmp(one.layer(l).data(), two.layer(l).data(), one.layer(l).size() * 4), 0);
  EXPECT_EQ(std::memcmp(one.water().data(), two.water().data(), one.water().size() * 4), 0);
}

TEST(HairyBrush, AStrokeIsTheSameWhateverElseIsPainted) {
  // The same stroke (same id) on another "frame" with other strokes elsewhere: same pixels.
  BrushParams dry;
  dry.dry_out = 120, dry.wetness = 60, dry.material = 20;
  Stroke s = stroke_through({V2f(20, 20), V2f(120, 40), V2f(180, 30)}, 3, 8, 0.8f, dry);
  s.id = 42;
  Stroke other = stroke_through({V2f(20, 150), V2f(180, 160)}, 3, 8, 1, dry);
  other.id = 3;
  Canvas alone = paint({s}, 200, 200, 9), together = paint({other, s}, 200, 200, 9);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 200; ++x) ASSERT_EQ(alone.layer(0).at(x, y), together.layer(0).at(x, y));
  // ...and its noise is its own: another id gives another stroke.
  s.id = 43;
  Canvas renamed = paint({s}, 200, 200, 9);
  EXPECT_NE(std::memcmp(alone.layer(0).data(), renamed.layer(0).data(), alone.layer(0).size() * 4),
            0);
}

TEST(BristleSums, FourLanesAgreeWithOneBristleAtATime) {
  BristleArrays b;
  b.resize(37);
  const int steps = 50;
  std::vector<uint8_t> dry(size_t(steps) * 3, 0);
  for (size_t i = 0; i < dry.size(); ++i)
    dry[i] = i >= size_t(steps) && random_bits({7, i}) % 3 == 0;
  for (size_t i = 0; i < b.count; ++i) {
    auto u = [&](uint64_t k) { return float(random_uniform({11, i, k})); };
    b.across[i] = -1 + 2 * float(i) / float(b.count - 1);
    b.along[i] = 2 * u(0) - 1, b.share[i] = 0.5f + 0.5f * u(1);
    b.tip_offset[i] = 0.1f * u(2), b.tip_across[i] = std::abs(b.across[i]);
    b.concentration[i] = 0.5f + 0.5f * u(3), b.ink_use[i] = 0.01f * u(4);
    b.dry_offset[i] = int32_t(steps * (i % 3));
  }
  int inked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto u = [&](uint64_t k) { return float(random_uniform({13, uint64_t(trial), k})); };
    PixelBrush px{
        6 * u(0) - 3, 2.5f, 1 / (0.5f + u(1)), 50 * u(2) - 2,     1 + 3 * u(3), 45,
        u(4) + 0.01f, 0,    2.5f / 3,          3 * (0.5f + u(1)), dry.data(),   steps - 2};
    px.inv_pressure = 1 / px.pressure;
    size_t i0 = size_t(37 * u(5)), i1 = std::min<size_t>(37, i0 + size_t(20 * u(6)));
    BristleSums fast = sum_bristles(b, i0, i1, px), slow = sum_bristles_reference(b, i0, i1, px);
    EXPECT_NEAR(fast.cover, slow.cover, 1e-5f) << trial;
    EXPECT_NEAR(fast.ink, slow.ink, 1e-5f) << trial;
    EXPECT_NEAR(fast.water, slow.water, 1e-5f) << trial;
    inked += slow.ink > 0.01f;
  }
  EXPECT_GT(inked, 50);  // the cases are not all empty
}

TEST(Canvas, LayersStaySeparateAndSumToTotalInk) {
  Stroke a = stroke_through({V2f(5, 10), V2f(60, 10)}, 2, 2);
  a.layer = 0;
  Stroke b = stroke_through({V2f(30, 0), V2f(30, 31)}, 2, 4);
  b.layer = 1;
  Canvas c(64, 32, {"outline", "hemp_fiber"});
  paint_strokes({a, b}, 1, c);
  Grid<float> total = c.total_ink();
  double ink0 = 0, ink1 = 0;
  for (size_t i = 0; i < total.size(); ++i) {
    EXPECT_FLOAT_EQ(total.data()[i], c.layer(0).data()[i] + c.layer(1).data()[i]);
    ink0 += c.layer(0).data()[i];
    ink1 += c.layer(1).data()[i];
  }
  EXPECT_GT(ink0, 0);
  EXPECT_GT(ink1, 0);
  EXPECT_EQ(c.layer(0).at(30, 28), 0.0f);  // the vertical stroke stayed in its own layer
  EXPECT_GT(c.layer(1).at(30, 28), 0.4f);
}

TEST(Canvas, InkOverInkBlendsByEquation55) {
  Canvas c(4, 4, {"a"});
  c.deposit(0, 1, 1, 0.5f, 0.1f);
  c.deposit(0, 1, 1, 0.5f, 0.2f);
  // In grey levels: inkNew = inkP * inkB / 255, i.e. (1 - d) multiplies.
  EXPECT_FLOAT_EQ(c.layer(0).at(1, 1), 0.75f);
  EXPECT_FLOAT_EQ(c.water().at(1, 1), 0.3f);
}

}  // namespace
}  // namespace tsun
