#include "tsun/scene/camera.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "test_files.h"
#include "tsun/terrain/registry.h"
#include "tsun/terrain/terrain.h"
#include "tsun/view/view_buffers.h"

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

// The default framing of a bare terrain, on the terrains we have, at reduced sizes of the
// 960x540 frame, the 540x1080 hanging scroll and the 2160x540 handscroll: the terrain fills at
// least 65% of the frame, the highest vertex is in its upper half (30% from the top), the eye is
// low (above the ground, below the summit), and the search is quick.
struct TerrainCase {
  const char* name;
  std::string path;
  double cell_size, height_scale;
};

std::vector<TerrainCase> terrains() {
  const std::string src = TSUN_SOURCE_DIR;
  return {
      {"li_river", src + "/samples/li_river/yangshuo_li_river_648x648_u16_feet.png", 90, 0.3048},
      {"karakoram", src + "/samples/karakoram/karakoram_648x648_u16_feet.png", 90, 0.3048},
      {"st_helens", src + "/samples/st_helens/st_helens_crater_2006_303x442_f32_utm10n.tif", 10, 1},
      {"mountain_obj", src + "/../shared/data/terrain/mountain_thingiverse991578_ccby.obj", 0, 1}};
}

const Terrain& terrain(const TerrainCase& c) {
  static std::map<std::string, Terrain> loaded;
  auto it = loaded.find(c.name);
  if (it == loaded.end()) {
    TerrainSettings t;
    t.source = c.path;
    if (c.cell_size > 0) t.cell_size = c.cell_size;
    t.height_scale = c.height_scale;
    it = loaded.emplace(c.name, load_terrain(builtin_terrain_readers(), t, Log())).first;
  }
  return it->second;
}

struct Format {
  const char* name;
  int width, height;
};
constexpr Format kFormats[] = {
    {"960x540", 480, 270}, {"540x1080", 270, 540}, {"2160x540", 1080, 270}};

double fill(const TriangleMesh& mesh, const ViewCamera& cam) {
  Grid<int32_t> faces = rasterise_faces(mesh, cam);
  size_t covered = 0;
  for (size_t i = 0; i < faces.size(); ++i) covered += faces.data()[i] >= 0;
  return double(covered) / faces.size();
}

TEST(Camera, DefaultFramingPaintsTheMountains) {
  for (const TerrainCase& c : terrains()) {
    if (!std::filesystem::exists(c.path)) {
      ADD_FAILURE() << "missing " << c.path;
      continue;
    }
    const TriangleMesh& mesh = terrain(c).mesh;
    size_t top = 0;
    for (size_t i = 1; i < mesh.positions.size(); ++i)
      if (mesh.positions[i].y > mesh.positions[top].y) top = i;
    const V3d summit = to_d(mesh.positions[top]);
    for (const Format& f : kFormats) {
      SCOPED_TRACE(std::string(c.name) + " " + f.name);
      const auto t0 = std::chrono::steady_clock::now();
      const CameraPose pose = default_camera(mesh, double(f.width) / f.height);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const ViewCamera cam(pose, f.width, f.height, 1e-3);
      const double covered = fill(mesh, cam);
      const V2d peak = cam.camera_to_pixel(cam.to_camera(summit));
      std::printf(
          "  %-12s %-8s fill %.3f  summit at %.2f across, %.2f down  eye %.0f below it  %.3f s\n",
          c.name, f.name, covered, peak.x / f.width, peak.y / f.height, summit.y - pose.position.y,
          seconds);
      EXPECT_GE(covered, 0.65);
      EXPECT_LT(cam.to_camera(summit).z, 0);
      EXPECT_GE(peak.x, 0);
      EXPECT_LE(peak.x, f.width);
      EXPECT_GE(peak.y / f.height, 0.24);  // in the upper half, 25 to 30% from the top
      EXPECT_LE(peak.y / f.height, 0.31);
      EXPECT_LT(pose.position.y, summit.y);  // a low vantage: looking up at the summit
      // "Well under a second" on a quiet machine; slack for a busy one (and for ASan).
      EXPECT_LT(seconds, 2.0 * testing::kTimeScale);
    }
  }
}

TEST(Camera, DefaultFramingIsTheSameForAnyThreadCount) {
  const TriangleMesh& mesh = terrain(terrains()[1]).mesh;
  const CameraPose all = default_camera(mesh, 16.0 / 9.0);
  CameraPose one;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = default_camera(mesh, 16.0 / 9.0);
  }
  EXPECT_EQ(all.position, one.position);
  EXPECT_EQ(all.look_at, one.look_at);
  EXPECT_EQ(all.fov, one.fov);
}

TEST(Camera, DefaultFramingOfATinyTerrainStillSeesIt) {
  // One triangle: nowhere to stand on, so the framing falls back to a view of the whole box.
  PolygonMesh p;
  p.positions = {V3f(0, 0, 0), V3f(10, 1, 0), V3f(0, 2, 10)};
  p.face_sizes = {3};
  p.face_indices = {0, 1, 2};
  const TriangleMesh mesh = triangulate(p);
  const CameraPose pose = default_camera(mesh, 16.0 / 9.0);
  const ViewCamera cam(pose, 160, 90, 1e-3);
  EXPECT_GT(fill(mesh, cam), 0.05);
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
