// The luminance map's light (cast shadows) and the mist's bands of bare paper (issue 14).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "test_meshes.h"
#include "tsun/render/mist.h"
#include "tsun/view/shadow_map.h"
#include "tsun/view/view_buffers.h"

namespace tsun {
namespace {

// A flat plain with a wall 20 m high along x = 0, 100 m long in z.
TriangleMesh plain_with_wall() {
  return testing::height_field(161, 2.5f, [](float x, float z) {
    return std::abs(x) < 2.0f && std::abs(z) < 50 ? 20.0f : 0.0f;
  });
}

TEST(Shadows, AWallShadowsThePlainBehindItAsFarAsTheSunAngleReaches) {
  // Sun from +x at 45 degrees: the wall's shadow falls on -x, 20 m long.
  const TriangleMesh mesh = plain_with_wall();
  const ShadowMap shadow(mesh, V3d(1, 1, 0), 1024);
  const V3d up(0, 1, 0);
  for (double z : {-30.0, 0.0, 30.0}) {
    EXPECT_GT(shadow.lit(V3d(10, 0, z), up), 0.99) << "sunny side, z " << z;
    EXPECT_LT(shadow.lit(V3d(-8, 0, z), up), 0.01) << "in the shadow, z " << z;
    EXPECT_LT(shadow.lit(V3d(-16, 0, z), up), 0.01) << "in the shadow, z " << z;
    EXPECT_GT(shadow.lit(V3d(-26, 0, z), up), 0.99) << "past the shadow's end, z " << z;
  }
  // Beside the wall's ends the sun reaches the plain.
  EXPECT_GT(shadow.lit(V3d(-10, 0, 70), up), 0.99);
  // The wall's own sunny top is lit, not its own shadow.
  EXPECT_GT(shadow.lit(V3d(0, 20, 0), up), 0.99);
}

TEST(Shadows, ShadedLuminanceIsAmbientInShadowAndTheSameForAnyThreadCount) {
  const TriangleMesh mesh = plain_with_wall();
  Shading s;
  s.fog = false;
  s.light_direction = V3d(1, 1, 0);
  s.ambient = 0.1, s.intensity = 0.9;
  std::shared_ptr<const ShadowMap> one, two;
  tbb::task_arena(1).execute([&] { one = std::make_shared<ShadowMap>(mesh, s.light_direction); });
  tbb::task_arena(2).execute([&] { two = std::make_shared<ShadowMap>(mesh, s.light_direction); });
  s.shadow = one;
  const V3d up(0, 1, 0);
  EXPECT_NEAR(shaded_luminance(s, V3d(-10, 0, 0), up, 100), 0.1, 1e-9);
  EXPECT_NEAR(shaded_luminance(s, V3d(10, 0, 0), up, 100), 0.1 + 0.9 * std::sqrt(0.5), 1e-6);
  for (double x = -40; x <= 40; x += 0.7)
    for (double z = -60; z <= 60; z += 3.1)
      ASSERT_EQ(one->lit(V3d(x, 0, z), up), two->lit(V3d(x, 0, z), up)) << x << "," << z;
}

TEST(Fog, TakesHalfTheToneAtHalfDistancePastItsStart) {
  Shading s;
  s.fog_start = 100, s.fog_half_distance = 400;
  EXPECT_EQ(fog_fraction(s, 50), 0);
  EXPECT_NEAR(fog_fraction(s, 500), 0.5, 1e-12);
  EXPECT_NEAR(fog_fraction(s, 900), 0.75, 1e-12);
  s.fog = false;
  EXPECT_EQ(fog_fraction(s, 900), 0);
}

TEST(Mist, BandsLeaveBarePaperInTheirHeartAndInkOutside) {
  // A plain seen from 10 m up, looking along it: depth grows up the frame.
  const TriangleMesh mesh = testing::height_field(201, 10.0f, [](float, float) { return 0.0f; });
  const ViewCamera cam({V3d(0, 10, 900), V3d(0, 0, 0), 40}, 320, 180, 0.01);
  Shading s;
  const ViewBuffers view = render_view(mesh, cam, s);
  MistBand band;
  band.from = 300, band.to = 600;
  const Grid<float> keep = mist_factor({band}, view, cam);
  // The band's heart is 330..570 m (its edges soften over a tenth of its depth); the factor is
  // blurred over a pixel, so test pixels whose neighbours are all in the heart.
  auto all_within = [&](int x, int y, float lo, float hi) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!view.depth.contains(x + dx, y + dy)) return false;
        const float n = view.depth.at(x + dx, y + dy);
        if (!(n > lo && n < hi)) return false;
      }
    return true;
  };
  int inside = 0, outside = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 4; x < 316; ++x) {
      const float d = view.depth.at(x, y);
      if (!std::isfinite(d)) continue;
      if (all_within(x, y, 330, 570)) {
        ++inside;
        EXPECT_LT(keep.at(x, y), 0.02f) << x << "," << y;
      }
      if (d < 200 || d > 700) {
        // Two pixels' blur from the band's edge.
        bool near_band = false;
        for (int dy = -3; dy <= 3; ++dy)
          if (y + dy >= 0 && y + dy < 180) {
            const float n = view.depth.at(x, y + dy);
            near_band |= std::isfinite(n) && n > 240 && n < 660;
          }
        if (!near_band) {
          ++outside;
          EXPECT_GT(keep.at(x, y), 0.98f) << x << "," << y;
        }
      }
    }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 1000);

  // Below a height only: a band whose top is under the plain keeps all the ink.
  band.below = -5, band.soft = 1;
  const Grid<float> high = mist_factor({band}, view, cam);
  for (size_t i = 0; i < high.size(); ++i) ASSERT_GT(high.data()[i], 0.999f);

  // Every layer fades alike, so the layers still add up to the total.
  Canvas canvas(320, 180, {"outline", "hemp_fiber"});
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) canvas.deposit(x % 2, x, y, 0.5f, 1.0f);
  band.below = 1e30, band.soft = 0;
  apply_mist({band}, view, cam, canvas);
  const Grid<float> total = canvas.total_ink();
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 320; ++x) {
      ASSERT_FLOAT_EQ(total.at(x, y), canvas.layer(0).at(x, y) + canvas.layer(1).at(x, y));
      ASSERT_NEAR(canvas.layer(x % 2).at(x, y), 0.5f * keep.at(x, y), 1e-6);
    }
}

}  // namespace
}  // namespace tsun
