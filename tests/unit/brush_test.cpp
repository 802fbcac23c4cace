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
#include "tsun/core/params.h"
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

// One bristle on the pixel's track, fully over it, with a full load and no gaps: what
// sum_bristles (the painter's inner loop) and its one-lane twin lay is its pressure weight.
BristleSums one_bristle(float f, float pressure, float edge, bool fast) {
  BristleArrays b;
  b.resize(1);
  b.share[0] = 1, b.tip_offset[0] = f, b.concentration[0] = 1;
  const std::vector<uint8_t> never_dry(16, 0);
  PixelBrush px{0, 1, 1, 5, 1, 10, pressure, 1 / pressure, 0, edge, never_dry.data(), 14};
  return fast ? sum_bristles(b, 0, 1, px) : sum_bristles_reference(b, 0, 1, px);
}

TEST(Bristles, ThePainterWeighsBristlesByEquation56) {
  // Eq. 5.6 with f = |b' - B| / 2B: W = (f / P)(P - 1) + 1 while f < P, else 0.
  auto eq56 = [](float f, float p) { return f < p ? f / p * (p - 1) + 1 : 0.0f; };
  int touching = 0;
  for (bool fast : {true, false})
    for (float p : {0.1f, 0.36f, 0.6f, 0.8f, 1.0f})
      for (float f = 0; f <= 1.2f; f += 0.05f) {
        if (std::abs(f - p) < 0.01f) continue;  // the contact edge, a hundredth wide here
        const BristleSums sum = one_bristle(f, p, 100, fast);
        EXPECT_NEAR(sum.water, eq56(f, p), 1e-5) << "f " << f << " P " << p << " fast " << fast;
        EXPECT_NEAR(sum.ink, sum.water, 1e-6);  // full load
        EXPECT_FLOAT_EQ(sum.cover, 1);          // it passes over the pixel either way
        touching += sum.water > 0;
      }
  EXPECT_GT(touching, 40);
  // The values the thesis's figures rest on.
  EXPECT_FLOAT_EQ(one_bristle(0, 0.6f, 100, true).water, 1);        // the tip gives all its ink
  EXPECT_FLOAT_EQ(one_bristle(0.3f, 0.6f, 100, true).water, 0.8f);  // (0.3 / 0.6)(0.6 - 1) + 1
  EXPECT_FLOAT_EQ(one_bristle(0.7f, 1, 100, true).water, 1);        // full pressure: all give all
  // At the contact edge f = P a bristle lifts over 1 / edge of f, from W(P) = P down to 0.
  EXPECT_NEAR(one_bristle(0.6f, 0.6f, 2, true).water, 0.6f * 0.5f, 1e-5);
  EXPECT_NEAR(one_bristle(0.5f, 0.6f, 2, true).water, eq56(0.5f, 0.6f) * 0.7f, 1e-5);
  EXPECT_EQ(one_bristle(0.9f, 0.6f, 2, true).water, 0);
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
  wet.ink_decreasing = 0.5f, wet.soaking = 0.4f, wet.material = 8;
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

// Flying white (5.3.2): where a stroke's bristles left the paper bare. The stroke is painted
// with its brush and again with dry_out 0 (no gaps, the rest the same); a pixel is in a gap
// where the stroke laid less than half of what the gapless brush laid there, inside the
// gapless stroke's body (where it laid at least 0.1).
struct GapMask {
  int W = 0, H = 0;
  std::vector<uint8_t> body, gap;
  std::vector<float> bare;  // 1 - laid / gapless, in the body (0 outside)
  bool in_body(int x, int y) const { return body[size_t(y) * W + x] != 0; }
  bool in_gap(int x, int y) const { return gap[size_t(y) * W + x] != 0; }
  // Share of the body's pixels with x0 <= x < x1 that are in a gap.
  double share(int x0, int x1) const {
    int inside = 0, bare = 0;
    for (int y = 0; y < H; ++y)
      for (int x = x0; x < x1; ++x) inside += in_body(x, y), bare += in_gap(x, y);
    return inside ? double(bare) / inside : 0;
  }
};

GapMask gap_mask(const Stroke& s, int W, int H) {
  Stroke gapless = s;
  gapless.brush.dry_out = 0;
  const Canvas with = paint({s}, W, H), without = paint({gapless}, W, H);
  GapMask m;
  m.W = W, m.H = H;
  m.body.assign(size_t(W) * H, 0), m.gap.assign(size_t(W) * H, 0), m.bare.assign(size_t(W) * H, 0);
  for (size_t i = 0; i < m.body.size(); ++i) {
    const float full = without.layer(0).data()[i], laid = with.layer(0).data()[i];
    m.body[i] = full >= 0.1f;
    m.gap[i] = m.body[i] && laid < full / 2;
    if (m.body[i]) m.bare[i] = std::clamp(1 - laid / full, 0.0f, 1.0f);
  }
  return m;
}

// A long straight stroke along +x (y = 60), 30 px wide, with a dry brush: rows run along the
// motion, columns across it.
Stroke dry_stroke(float dry_out = 40, float wetness = 120, uint64_t id = 5) {
  BrushParams brush;  // the defaults, drier
  brush.dry_out = dry_out, brush.wetness = wetness, brush.ink_decreasing = 0.6f;
  Stroke s =
      stroke_through({V2f(20, 60), V2f(220, 60), V2f(420, 60), V2f(620, 60)}, 4, 15, 1, brush);
  s.id = id;
  return s;
}
constexpr int kDryW = 640, kDryH = 120;

// Length of the runs of gap pixels along rows (along the motion) and down columns (across it),
// over the body between x0 and x1: the mean over the gap pixels of the run each is in (so a
// fleck at a streak's frayed end weighs as little as its few pixels), pooled over strokes.
struct GapRuns {
  double along2 = 0, across2 = 0, pixels = 0;
  void add(const GapMask& m, int x0, int x1) {
    for (int y = 0; y < m.H; ++y)
      for (int x = x0, run = 0; x <= x1; ++x) {
        if (x < x1 && m.in_gap(x, y)) {
          ++run;
        } else {
          along2 += double(run) * run, pixels += run, run = 0;
        }
      }
    for (int x = x0; x < x1; ++x)
      for (int y = 0, run = 0; y <= m.H; ++y) {
        if (y < m.H && m.in_gap(x, y)) {
          ++run;
        } else {
          across2 += double(run) * run, run = 0;
        }
      }
  }
  double along() const { return pixels ? along2 / pixels : 0; }
  double across() const { return pixels ? across2 / pixels : 0; }
};

TEST(FlyingWhite, GapsAreStreaksAlongTheBristleTracks) {
  // Eight strokes, from where the brush begins to break to where most tracks have run dry
  // (x 170 to 520; past it the stroke frays out across its whole width).
  GapRuns runs;
  double share = 0;
  for (uint64_t id = 1; id <= 8; ++id) {
    const GapMask m = gap_mask(dry_stroke(50, 110, id), kDryW, kDryH);
    runs.add(m, 170, 520);
    share += m.share(170, 520) / 8;
  }
  EXPECT_GT(share, 0.03);  // the brush did break there
  // Streaks run along the motion several times as far as across it, and are a few bristle
  // tracks wide (the 30 px are 17 tracks, each with a footprint of about 3 px).
  EXPECT_GT(runs.along(), 6 * runs.across())
      << "along " << runs.along() << " across " << runs.across();
  EXPECT_LT(runs.across(), 10);  // a third of the width
}

TEST(FlyingWhite, GapsGrowTowardsTheStrokesEnd) {
  for (uint64_t id = 1; id <= 8; ++id) {
    const GapMask m = gap_mask(dry_stroke(50, 110, id), kDryW, kDryH);
    const double first = m.share(20, 220), middle = m.share(220, 420), last = m.share(420, 620);
    EXPECT_LT(first, 0.02) << "stroke " << id;  // the brush has only just touched
    EXPECT_GT(middle, first) << "stroke " << id;
    EXPECT_GT(last, middle + 0.1) << "stroke " << id << ": " << middle << " then " << last;
  }
}

TEST(FlyingWhite, MoreDryOutMoreGapsWetterFewer) {
  double previous = -1;
  for (float dry_out : {20.0f, 60.0f, 120.0f, 200.0f}) {
    const double share = gap_mask(dry_stroke(dry_out), kDryW, kDryH).share(20, 620);
    EXPECT_GT(share, previous + 0.01) << "dry_out " << dry_out;
    previous = share;
  }
  previous = 2;
  for (float wetness : {40.0f, 100.0f, 160.0f}) {
    const double share = gap_mask(dry_stroke(60, wetness), kDryW, kDryH).share(20, 620);
    EXPECT_LT(share, previous - 0.01) << "wetness " << wetness;
    previous = share;
  }
  EXPECT_GT(previous, 0);  // even the wettest of these breaks a little near its end
  // A brush with no dry-out has no gaps at all.
  EXPECT_EQ(gap_mask(dry_stroke(0), kDryW, kDryH).share(0, kDryW), 0);
}

TEST(FlyingWhite, GapLengthSetsHowLongTheStreaksRun) {
  double previous = 0;
  for (float length : {0.05f, 0.15f, 0.45f}) {
    GapRuns runs;
    for (uint64_t id = 1; id <= 8; ++id) {
      Stroke s = dry_stroke(50, 110, id);
      s.brush.gap_length = length;
      runs.add(gap_mask(s, kDryW, kDryH), 30, 520);
    }
    EXPECT_GT(runs.along(), 1.2 * previous) << "gap_length " << length;
    previous = runs.along();
  }
}

TEST(FlyingWhite, AClippedStrokeKeepsItsGapsWhereTheyWere) {
  // A gently curved stroke with its own length parameter at each control point; the clipped
  // one is its second half, points 4 to 8 with their along values 0.5 to 1, as a style gives
  // a stretch of a streamline cut by the frame.
  Stroke whole = dry_stroke(80, 100);
  whole.points.clear();
  for (int k = 0; k <= 8; ++k) {
    StrokePoint c{V2f(20 + 75.0f * k, 60 + 12 * std::sin(0.7f * k)), 4, 15, 1, 1};
    c.along = k / 8.0f;
    whole.points.push_back(c);
  }
  Stroke half = whole;
  half.points.assign(whole.points.begin() + 4, whole.points.end());
  const GapMask mw = gap_mask(whole, kDryW, kDryH), mh = gap_mask(half, kDryW, kDryH);
  // Compared from past point 5 (the spline's first segment of the clipped stroke leaves its
  // start with another tangent) to the end cap.
  const int x0 = 20 + 75 * 5 + 20, x1 = 20 + 75 * 8 - 10;
  // How bare each pixel is, the one stroke against the other (a pixel half in a gap can fall
  // either side of a mask's line for a hair's difference in ink).
  int gaps = 0;
  double bare = 0, differ = 0;
  for (int y = 0; y < kDryH; ++y)
    for (int x = x0; x < x1; ++x) {
      const size_t i = size_t(y) * kDryW + x;
      gaps += mw.in_gap(x, y);
      bare += mw.bare[i], differ += std::abs(mw.bare[i] - mh.bare[i]);
    }
  EXPECT_GT(gaps, 300);  // the second half is well broken
  EXPECT_LT(differ, 0.03 * bare) << differ << " of " << bare << " bare moved";
  // And the ink itself (the load left is the stroke's own too).
  const Canvas cw = paint({whole}, kDryW, kDryH), ch = paint({half}, kDryW, kDryH);
  double diff = 0, sum = 0;
  for (int y = 0; y < kDryH; ++y)
    for (int x = x0; x < x1; ++x)
      diff += std::abs(cw.layer(0).at(x, y) - ch.layer(0).at(x, y)), sum += cw.layer(0).at(x, y);
  EXPECT_LT(diff, 0.02 * sum);
  // Without its along values the clipped stroke would start full and dry out elsewhere.
  Stroke unset = half;
  for (StrokePoint& c : unset.points) c.along = -1;
  const GapMask mu = gap_mask(unset, kDryW, kDryH);
  double moved = 0;
  for (size_t i = 0; i < mw.bare.size(); ++i)
    if (int(i % kDryW) >= x0 && int(i % kDryW) < x1) moved += std::abs(mw.bare[i] - mu.bare[i]);
  EXPECT_GT(moved, 0.3 * bare);
}

TEST(FlyingWhite, UnsetAlongIsTheArcLengthOverTheLength) {
  const HairyBrush brush(3);
  Stroke s = dry_stroke();
  s.points[1].position.y += 40;  // not evenly spaced in arc length
  const PreparedStroke p = brush.prepare(s, kDryW, kDryH);
  ASSERT_GT(p.along.size(), 10u);
  for (size_t k = 0; k < p.along.size(); ++k) EXPECT_NEAR(p.along[k], p.arc[k] / p.length, 1e-6);
  // Given, it is interpolated between the control points like the ink.
  for (size_t k = 0; k < s.points.size(); ++k) s.points[k].along = 0.5f + 0.1f * float(k);
  const PreparedStroke q = brush.prepare(s, kDryW, kDryH);
  EXPECT_NEAR(q.along.front(), 0.5f, 1e-6);
  EXPECT_NEAR(q.along.back(), 0.8f, 1e-6);
  for (size_t k = 1; k < q.along.size(); ++k) EXPECT_GE(q.along[k], q.along[k - 1] - 1e-6f);
  // One point without a usable value: all from the arc length.
  s.points[2].along = std::nanf("");
  const PreparedStroke r = brush.prepare(s, kDryW, kDryH);
  for (size_t k = 0; k < r.along.size(); ++k) EXPECT_NEAR(r.along[k], r.arc[k] / r.length, 1e-6);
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

// Every parameter the brush declares changes what it lays (issue 15: none may do nothing).
// A vertical and a slanted stroke with a dry brush, as deposits for the diffusion (which carry
// the coarse carbon too).
TEST(HairyBrush, EveryDeclaredParameterChangesTheStrokes) {
  auto lay = [](const ParamSet& set) {
    BrushParams brush = brush_params_from(set);
    Stroke v = stroke_through({V2f(20, 40), V2f(160, 30), V2f(300, 45)}, 3, 8, 0.8f, brush);
    v.id = 1;
    Stroke s = stroke_through({V2f(20, 110), V2f(160, 95), V2f(300, 115)}, 6, 20, 1, brush);
    s.id = 2, s.technique = Technique::Slanted;
    TiledDeposits deposits;
    paint_strokes({v, s}, 4, 320, 150, 16, deposits);
    return deposits.flat();
  };
  auto same = [](const std::vector<InkDeposit>& a, const std::vector<InkDeposit>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].papel != b[i].papel || a[i].step != b[i].step || a[i].water != b[i].water ||
          a[i].fine != b[i].fine || a[i].coarse != b[i].coarse)
        return false;
    return true;
  };
  ParamSet base = defaults_of(brush_param_decls());
  base.set("dry_out", 60.0), base.set("wetness", 110.0), base.set("ink_decreasing", 0.5);
  base.set("k3", 0.5);  // so P3's a3, b3, c3 count (eq. 5.8)
  const std::vector<InkDeposit> reference = lay(base);
  ASSERT_GT(reference.size(), 1000u);
  for (const ParamDecl& d : brush_param_decls()) {
    ParamSet changed = base;
    if (d.type == ParamType::Float) {
      const double now = changed.real(d.name);
      changed.set(d.name, now + 0.3 * ((now < d.max ? d.max : d.min) - now));
    } else if (d.type == ParamType::Int) {
      const int64_t now = changed.integer(d.name);
      changed.set(d.name, now < int64_t(d.max) ? now + 1 : now - 1);
    } else {
      ASSERT_EQ(d.type, ParamType::Choice) << d.name;
      for (const std::string& c : d.choices)
        if (c != changed.choice(d.name)) {
          changed.set(d.name, c);
          break;
        }
    }
    EXPECT_FALSE(same(lay(changed), reference)) << d.name << " changes nothing";
  }
}

TEST(BristleSums, FourLanesAgreeWithOneBristleAtATime) {
  BristleArrays b;
  b.resize(37);
  const int steps = 50;
  std::vector<uint8_t> dry(size_t(steps) * 3, 0);
  for (size_t i = 0; i < dry.size(); ++i)
    dry[i] =
        i >= size_t(steps) ? uint8_t(random_bits({7, i}) % 3 == 0 ? 255 : random_bits({8, i})) : 0;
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
