// The .chan reader by its definitions: rotations turn the camera's -Z view and +Y up as the
// Euler order says, a Z-up file is the Y-up file turned a quarter about X, comments and blank
// lines are skipped, and frames come back in order.
#include <gtest/gtest.h>

#include <cmath>

#include "test_files.h"
#include "tsun/core/error.h"
#include "tsun/scene/camera_file.h"

namespace tsun {
namespace {

using testing::temp_folder;
using testing::write_text;

void expect_near(const V3d& a, const V3d& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol) << a << " vs " << b;
  EXPECT_NEAR(a.y, b.y, tol) << a << " vs " << b;
  EXPECT_NEAR(a.z, b.z, tol) << a << " vs " << b;
}

TEST(ChanFile, RotationsFollowTheEulerOrder) {
  auto dir = temp_folder();
  // A quarter turn about Y (yaw left) alone: looking down -X, up still +Y.
  const std::string yaw = write_text(dir / "yaw.chan",
                                     "# frame tx ty tz rx ry rz fov\n\n"
                                     "1 1 2 3 0 90 0 40\n");
  CameraTrack t = read_chan_file(yaw, {});
  ASSERT_EQ(t.samples.size(), 1u);
  expect_near(t.samples[0].position, V3d(1, 2, 3));
  expect_near(t.samples[0].forward, V3d(-1, 0, 0));
  expect_near(t.samples[0].up, V3d(0, 1, 0));
  EXPECT_EQ(t.samples[0].fov, 40);
  // The two orders differ: XYZ applies X first, ZYX applies it last.
  const std::string both = write_text(dir / "both.chan", "1 0 0 0 90 90 0 40\n");
  CameraTrack xyz = read_chan_file(both, {"XYZ", true, 40});
  CameraTrack zyx = read_chan_file(both, {"ZYX", true, 40});
  // XYZ: R = Ry(90) Rx(90); Rx(90) takes -Z to +Y, and Ry leaves +Y: looking up.
  expect_near(xyz.samples[0].forward, V3d(0, 1, 0));
  // ZYX: R = Rx(90) Ry(90); Ry(90) takes -Z to -X, and Rx leaves X: looking down -X.
  expect_near(zyx.samples[0].forward, V3d(-1, 0, 0));
}

TEST(ChanFile, AZUpFileIsTheYUpFileTurned) {
  auto dir = temp_folder();
  // Blender's Z-up camera at (5, -10, 2) looking along +Y (rx 90): in Y-up it sits at
  // (5, 2, 10) and looks along -Z.
  const std::string z = write_text(dir / "z.chan", "7 5 -10 2 90 0 0 35\n3 0 0 0 90 0 0 35\n");
  CameraTrack t = read_chan_file(z, {"XYZ", false, 40});
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].frame, 3);  // in frame order
  EXPECT_EQ(t.samples[1].frame, 7);
  expect_near(t.samples[1].position, V3d(5, 2, 10));
  expect_near(t.samples[1].forward, V3d(0, 0, -1));
  expect_near(t.samples[1].up, V3d(0, 1, 0));
  EXPECT_EQ(t.at(7), &t.samples[1]);
  EXPECT_EQ(t.at(5), nullptr);
  EXPECT_EQ(missing_frames(t, {3, 4, 5, 6, 7, 9}), "4-6, 9");
}

TEST(ChanFile, SevenColumnsTakeTheGivenFieldOfView) {
  auto dir = temp_folder();
  CameraTrack t = read_chan_file(write_text(dir / "c.chan", "1 0 0 0 0 0 0\n"), {"XYZ", true, 33});
  EXPECT_EQ(t.samples[0].fov, 33);
  EXPECT_THROW(read_chan_file(write_text(dir / "d.chan", "1 0 0 0 0 0 0\n1 0 0 0 0 0 0\n"), {}),
               InputError);  // frame 1 twice
  EXPECT_THROW(read_chan_file(write_text(dir / "e.chan", "1.5 0 0 0 0 0 0\n"), {}), InputError);
  EXPECT_THROW(read_chan_file(write_text(dir / "f.chan", "# nothing\n"), {}), InputError);
}

}  // namespace
}  // namespace tsun
