#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "test_meshes.h"
#include "tsun/view/outline_paths.h"
#include "tsun/view/view_buffers.h"

namespace tsun {
namespace {

TEST(Rasteriser, PlaneOfKnownDepth) {
  // A big plane z = -10 in front of a camera at the origin looking down -Z.
  PolygonMesh quad;
  quad.positions = {V3f(-100, -100, -10), V3f(100, -100, -10), V3f(100, 100, -10),
                    V3f(-100, 100, -10)};
  quad.face_sizes = {4};
  quad.face_indices = {0, 1, 2, 3};
  TriangleMesh mesh = triangulate(quad);
  ViewCamera cam({V3d(0, 0, 0), V3d(0, 0, -1), 60}, 160, 90, 0.01);
  Shading s;
  s.fog = false;
  ViewBuffers v = render_view(mesh, cam, s);
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 160; ++x) {
      ASSERT_GE(v.face.at(x, y), 0) << x << "," << y;  // no cracks along the diagonal
      V3d dir = cam.ray_direction(x + 0.5, y + 0.5);
      EXPECT_NEAR(v.depth.at(x, y), 10.0 / -dir.z, 1e-4);
      EXPECT_NEAR(v.normal.at(x, y).z, 1.0f, 1e-5);
    }
}

TEST(Rasteriser, NearerTriangleWinsAndEmptyPixelsAreInfinite) {
  PolygonMesh m;
  m.positions = {V3f(-1, -1, -5), V3f(1, -1, -5), V3f(0, 1, -5),
                 V3f(-1, -1, -3), V3f(1, -1, -3), V3f(0, 1, -3)};
  m.face_sizes = {3, 3};
  m.face_indices = {0, 1, 2, 3, 4, 5};
  TriangleMesh mesh = triangulate(m);
  ViewCamera cam({V3d(0, 0, 0), V3d(0, 0, -1), 90}, 64, 64, 0.01);
  ViewBuffers v = render_view(mesh, cam, Shading());
  EXPECT_EQ(v.face.at(32, 32), 1);
  EXPECT_NEAR(v.depth.at(32, 32), 3.0, 0.01);
  EXPECT_EQ(v.face.at(0, 0), -1);
  EXPECT_TRUE(std::isinf(v.depth.at(0, 0)));
}

TEST(Rasteriser, SameBuffersForAnyThreadCount) {
  TriangleMesh mesh = testing::bumpy_grid(120, 1.0f, 6.0f, 42);
  ViewCamera cam({V3d(60, 40, 150), V3d(60, 0, 40), 50}, 320, 180, 0.01);
  ViewBuffers one, two;
  tbb::task_arena(1).execute([&] { one = render_view(mesh, cam, Shading()); });
  tbb::task_arena(2).execute([&] { two = render_view(mesh, cam, Shading()); });
  ASSERT_EQ(one.face.size(), two.face.size());
  for (size_t i = 0; i < one.face.size(); ++i) {
    ASSERT_EQ(one.face.data()[i], two.face.data()[i]);
    ASSERT_EQ(one.luminance.data()[i], two.luminance.data()[i]);
  }
}

TEST(Silhouette, SphereGivesOneClosedLoopOfTheExpectedRadius) {
  const double R = 1, fov = 30;
  TriangleMesh mesh = testing::sphere(float(R));
  auto edges = build_edges(mesh);
  V3d eye(0.3, 0.2, 5);
  ViewCamera cam({eye, V3d(0, 0, 0), fov}, 400, 400, 0.01);
  ViewBuffers view = render_view(mesh, cam, Shading());
  OutlineOptions opt;
  std::vector<OutlinePath> paths = find_outline_paths(mesh, edges, cam, view, opt);
  ASSERT_EQ(paths.size(), 1u);
  const OutlinePath& loop = paths[0];
  EXPECT_LT((loop.points.front() - loop.points.back()).length(), 1.0f);  // closed
  // The silhouette of a sphere seen from distance D is a circle of angular radius asin(R / D).
  const double D = eye.length();
  const double expected = 200 * std::tan(std::asin(R / D)) / std::tan(fov * M_PI / 360);
  V2d centre = cam.camera_to_pixel(cam.to_camera(V3d(0, 0, 0)));
  for (const V2f& p : loop.points)
    EXPECT_NEAR((V2d(p.x, p.y) - centre).length(), expected, expected * 0.02);
  EXPECT_NEAR(loop.length(), 2 * M_PI * expected, 2 * M_PI * expected * 0.03);
}

// A sharp ridge facing the camera (a roof, 45 degrees a side) is a crease line all along its
// top; the same shape upside down (a valley) and gentle ridges are not; crease_angle 0 is none.
TEST(Creases, SharpConvexRidgesFacingTheCameraAreLines) {
  auto roof = [](float sign, float slope) {
    return testing::height_field(81, 1.0f,
                                 [=](float x, float) { return sign * slope * (20 - std::abs(x)); });
  };
  const TriangleMesh ridge = roof(1, 1), valley = roof(-1, 1), gentle = roof(1, 0.2f);
  const V3d eye(0, 60, 80);  // above and in front: both slopes face it
  const OutlineEdges sharp = find_outline_edges(ridge, build_edges(ridge), eye, 30);
  ASSERT_GE(sharp.crease.size(), 60u);
  const MeshEdges edges = build_edges(ridge);
  for (int e : sharp.crease) {
    EXPECT_NEAR(ridge.positions[edges[e].v0].x, 0, 1e-4);
    EXPECT_NEAR(ridge.positions[edges[e].v1].x, 0, 1e-4);
  }
  EXPECT_TRUE(find_outline_edges(ridge, edges, eye, 0).crease.empty());
  EXPECT_TRUE(find_outline_edges(valley, build_edges(valley), eye, 30).crease.empty());
  EXPECT_TRUE(find_outline_edges(gentle, build_edges(gentle), eye, 30).crease.empty());
}

TEST(Silhouette, HiddenBordersAreCut) {
  // A sphere in front of a plane's border: the part of the border behind the sphere is hidden.
  PolygonMesh quad;
  quad.positions = {V3f(-5, -0.2f, -8), V3f(5, -0.2f, -8), V3f(5, -0.2f, -18), V3f(-5, -0.2f, -18)};
  quad.face_sizes = {4};
  quad.face_indices = {0, 1, 2, 3};
  TriangleMesh plane = triangulate(quad);
  auto edges = build_edges(plane);
  ViewCamera cam({V3d(0, 0, 0), V3d(0, -0.2, -10), 60}, 300, 200, 0.01);
  ViewBuffers open_view = render_view(plane, cam, Shading());
  OutlineOptions opt;
  opt.silhouettes = false;
  size_t open_runs = find_outline_paths(plane, edges, cam, open_view, opt).size();
  // Now put a wall in front of the middle of the near border, and keep only the plane's edges.
  TriangleMesh both = plane;
  int base = int(both.positions.size());
  for (V3f p : {V3f(-0.5f, -1, -5), V3f(0.5f, -1, -5), V3f(0.5f, 1, -5), V3f(-0.5f, 1, -5)})
    both.positions.push_back(p);
  both.triangles.push_back({base, base + 1, base + 2});
  both.triangles.push_back({base, base + 2, base + 3});
  both.face_normals.push_back(V3f(0, 0, 1));
  both.face_normals.push_back(V3f(0, 0, 1));
  for (int i = 0; i < 4; ++i) both.vertex_normals.push_back(V3f(0, 0, 1));
  ViewBuffers blocked = render_view(both, cam, Shading());
  auto runs = find_outline_paths(plane, edges, cam, blocked, opt);
  // The wall hides the middle of the near and of the far border: two cuts, two more runs.
  EXPECT_EQ(runs.size(), open_runs + 2);
  V2d lo = cam.camera_to_pixel(cam.to_camera(V3d(-0.5, 1, -5)));
  V2d hi = cam.camera_to_pixel(cam.to_camera(V3d(0.5, -1, -5)));
  for (const OutlinePath& run : runs)
    for (const V2f& p : run.points)
      EXPECT_FALSE(p.x > lo.x + 2 && p.x < hi.x - 2 && p.y > lo.y + 2 && p.y < hi.y - 2)
          << "a line drawn through the wall at " << p;
}

// Borders far longer than the frame is wide, crossing it: each line runs from the frame's left
// edge to its right (only the part near the frame is sampled; that must not cut into it), for
// a level camera and a rolled one whose lines cross the top and bottom edges too.
TEST(Silhouette, LinesCrossingTheFrameRunEdgeToEdge) {
  PolygonMesh quad;
  quad.positions = {V3f(-400, -0.2f, -8), V3f(400, -0.2f, -8), V3f(400, -0.2f, -18),
                    V3f(-400, -0.2f, -18)};
  quad.face_sizes = {4};
  quad.face_indices = {0, 1, 2, 3};
  TriangleMesh plane = triangulate(quad);
  auto edges = build_edges(plane);
  OutlineOptions opt;
  opt.silhouettes = false;
  const int W = 300, H = 200;
  for (const V3d up : {V3d(0, 1, 0), V3d(0.5, 1, 0)}) {
    CameraPose pose{V3d(0, 0, 0), V3d(0, -0.2, -10), 60, up.normalized()};
    ViewCamera cam(pose, W, H, 0.01);
    ViewBuffers view = render_view(plane, cam, Shading());
    std::vector<OutlinePath> runs = find_outline_paths(plane, edges, cam, view, opt);
    ASSERT_EQ(runs.size(), 2u) << "the near and the far border, each one run";
    for (const OutlinePath& run : runs) {
      const V2f a = run.points.front(), b = run.points.back();
      // Each end within a sample (half a pixel) and a pixel of where the line leaves the frame.
      for (const V2f& end : {a, b}) {
        const float to_edge = std::min({end.x, W - end.x, end.y, H - end.y});
        EXPECT_LT(to_edge, 1.5f) << "a line ends inside the frame at " << end;
      }
      EXPECT_GT((b - a).length(), W * 0.9f);
    }
  }
}

}  // namespace
}  // namespace tsun
