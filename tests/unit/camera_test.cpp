#include "tsun/scene/camera.h"

#include <gtest/gtest.h>

namespace tsun {
namespace {

std::vector<CameraKey> keys() {
  return {{1, V3d(0, 10, 0), V3d(0, 0, -10), 40, {}},
          {11, V3d(10, 12, 0), V3d(5, 0, -10), 50, {}},
          {31, V3d(20, 10, 5), V3d(10, 0, -10), 30, {}}};
}

TEST(Camera, PassesThroughKeysAndHoldsOutside) {
  auto k = keys();
  for (const CameraKey& key : k) {
    CameraPose p = interpolate_camera(k, key.frame);
    EXPECT_NEAR((p.position - key.position).length(), 0, 1e-9);
    EXPECT_NEAR(p.fov, key.fov, 1e-9);
  }
  EXPECT_NEAR((interpolate_camera(k, -100).position - k[0].position).length(), 0, 1e-12);
  EXPECT_NEAR((interpolate_camera(k, 500).look_at - k[2].look_at).length(), 0, 1e-12);
  // Order of the keys in the file does not matter.
  auto reversed = std::vector<CameraKey>(k.rbegin(), k.rend());
  EXPECT_NEAR(
      (interpolate_camera(reversed, 7.3).position - interpolate_camera(k, 7.3).position).length(),
      0, 1e-12);
}

TEST(Camera, VelocityIsContinuousAtAKey) {
  auto k = keys();
  const double h = 1e-4;
  V3d before = (interpolate_camera(k, 11).position - interpolate_camera(k, 11 - h).position) / h;
  V3d after = (interpolate_camera(k, 11 + h).position - interpolate_camera(k, 11).position) / h;
  EXPECT_NEAR((before - after).length(), 0, 1e-3);
  // Linear interpolation would have a kink here: the two segments' mean velocities differ.
  V3d chord1 = (k[1].position - k[0].position) / 10, chord2 = (k[2].position - k[1].position) / 20;
  EXPECT_GT((chord1 - chord2).length(), 0.1);
}

TEST(Camera, DefaultFramingShowsTheWholeBox) {
  Box3f box(V3f(0, 100, 0), V3f(58000, 1700, 58000));
  CameraPose pose = default_camera(box, 16.0 / 9.0);
  ViewCamera cam(pose, 1600, 900, 1.0);
  EXPECT_GT(pose.position.z, box.max.z);  // from the south
  EXPECT_GT(pose.position.y, box.max.y);  // from above
  double margin = 1e9;
  for (int i = 0; i < 8; ++i) {
    V3d corner(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
               i & 4 ? box.max.z : box.min.z);
    V2d p = cam.camera_to_pixel(cam.to_camera(corner));
    EXPECT_GE(p.x, 0);
    EXPECT_LE(p.x, 1600);
    EXPECT_GE(p.y, 0);
    EXPECT_LE(p.y, 900);
    margin = std::min({margin, p.x, 1600 - p.x, p.y, 900 - p.y});
  }
  EXPECT_LT(margin, 100);  // and fills it: some corner is near an edge
}

TEST(Camera, ProjectionAndRaysAgree) {
  ViewCamera cam({V3d(1, 2, 3), V3d(4, 0, -5), 45}, 640, 360, 0.01);
  V3d p(3, 0.5, -2);
  V2d px = cam.camera_to_pixel(cam.to_camera(p));
  V3d dir = cam.ray_direction(px.x, px.y);
  EXPECT_NEAR((dir - (p - cam.position()).normalized()).length(), 0, 1e-9);
}

}  // namespace
}  // namespace tsun
