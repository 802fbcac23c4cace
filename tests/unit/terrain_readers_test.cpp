#include <gtest/gtest.h>

#include <cmath>

#include "test_files.h"
#include "tsun/core/error.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/registry.h"
#include "tsun/terrain/terrain.h"

namespace tsun {
namespace {

using testing::temp_folder;
using testing::write_image;
using testing::write_text;

TerrainSettings settings_for(const std::string& path) {
  TerrainSettings t;
  t.source = path;
  t.source_location = {path, 0, 0};
  return t;
}

TerrainData read(const std::string& path, TerrainSettings t) {
  t.source = path;
  t.source_location = {path, 0, 0};
  return read_terrain(builtin_terrain_readers(), t, Log());
}

// A 3x2 ramp: heights 0..5 as stored.
const std::vector<float> kRamp{0, 1, 2, 3, 4, 5};

void expect_ramp(const TerrainData& d, double cell, double scale) {
  ASSERT_EQ(d.mesh.positions.size(), 6u);
  EXPECT_EQ(d.mesh.face_sizes.size(), 2u);  // (3-1) x (2-1) quads
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(d.mesh.positions[i].x, (i % 3) * cell, 1e-4);
    EXPECT_NEAR(d.mesh.positions[i].z, (i / 3) * cell, 1e-4);
    EXPECT_NEAR(d.mesh.positions[i].y, kRamp[i] * scale, 1e-4);
  }
}

TEST(HeightMaps, IntegerAndFloatFormatsKeepStoredValues) {
  auto dir = temp_folder();
  TerrainSettings t;
  t.cell_size = 90;
  t.height_scale = 0.3048;
  std::vector<float> big{0, 1000, 2000, 3000, 4000, 65535};
  auto png16 = write_image(dir / "a16.png", 3, 2, OIIO::TypeDesc::UINT16, big);
  TerrainData d = read(png16, t);
  EXPECT_NEAR(d.mesh.positions[5].y, 65535 * 0.3048, 1e-2);  // not normalised to 1
  expect_ramp(read(write_image(dir / "a8.png", 3, 2, OIIO::TypeDesc::UINT8, kRamp), t), 90, 0.3048);
  expect_ramp(read(write_image(dir / "u16.tif", 3, 2, OIIO::TypeDesc::UINT16, kRamp), t), 90,
              0.3048);
  expect_ramp(read(write_image(dir / "i16.tif", 3, 2, OIIO::TypeDesc::INT16, kRamp), t), 90,
              0.3048);
  expect_ramp(read(write_image(dir / "f32.tif", 3, 2, OIIO::TypeDesc::FLOAT, kRamp), t), 90,
              0.3048);
  expect_ramp(read(write_image(dir / "tiled.tif", 3, 2, OIIO::TypeDesc::FLOAT, kRamp, 16), t), 90,
              0.3048);
  expect_ramp(read(write_image(dir / "f.exr", 3, 2, OIIO::TypeDesc::FLOAT, kRamp), t), 90, 0.3048);
}

TEST(HeightMaps, NegativeInt16HeightsSurvive) {
  auto dir = temp_folder();
  TerrainData d =
      read(write_image(dir / "n.tif", 2, 2, OIIO::TypeDesc::INT16, {-100, -5, 0, 7}), {});
  EXPECT_FLOAT_EQ(d.mesh.positions[0].y, -100);
}

TEST(HeightMaps, NoDataMakesHolesNotCliffs) {
  auto dir = temp_folder();
  // 4x4 grid, the sample at (1, 1) is no-data: the four cells around it go, the rest stay.
  std::vector<float> h(16, 10.0f);
  h[1 * 4 + 1] = -9999;
  TerrainSettings t;
  t.nodata = -9999;
  TerrainData d = read(write_image(dir / "hole.tif", 4, 4, OIIO::TypeDesc::FLOAT, h), t);
  EXPECT_EQ(d.nodata_samples, 1u);
  EXPECT_EQ(d.mesh.face_sizes.size(), 9u - 4u);
  for (const V3f& p : d.mesh.positions) EXPECT_FLOAT_EQ(p.y, 10.0f);  // no vertex dragged down
  // NaN in a float map is no-data without being told.
  h[1 * 4 + 1] = NAN;
  TerrainData n = read(write_image(dir / "nan.exr", 4, 4, OIIO::TypeDesc::FLOAT, h), {});
  EXPECT_EQ(n.mesh.face_sizes.size(), 5u);
}

TEST(HeightMaps, TooSmallTruncatedAndMissingAreInputErrors) {
  auto dir = temp_folder();
  EXPECT_THROW(read(write_image(dir / "one.png", 1, 1, OIIO::TypeDesc::UINT16, {3}), {}),
               InputError);
  auto good =
      write_image(dir / "good.png", 64, 64, OIIO::TypeDesc::UINT16, std::vector<float>(4096, 7));
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  write_text(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(read((dir / "cut.png").string(), {}), InputError);
  write_text(dir / "junk.tif", "this is not a tiff at all");
  EXPECT_THROW(read((dir / "junk.tif").string(), {}), InputError);
  EXPECT_THROW(read((dir / "absent.png").string(), {}), InputError);
}

TEST(AsciiGrid, ReadsHeaderCellSizeAndNoData) {
  auto dir = temp_folder();
  auto path = write_text(dir / "g.asc",
                         "ncols 3\nnrows 2\nxllcorner 1000\nyllcorner 2000\ncellsize 30\n"
                         "NODATA_value -9999\n0 1 2\n3 4 5\n");
  TerrainData d = read(path, {});
  EXPECT_EQ(d.cell_size, 30);
  expect_ramp(d, 30, 1);
  auto holes = write_text(dir / "h.asc",
                          "ncols 3\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\n"
                          "nodata_value -9999\n0 -9999 2\n3 4 5\n");
  EXPECT_EQ(read(holes, {}).mesh.face_sizes.size(), 0u + 0u);  // both cells touch the hole
}

TEST(AsciiGrid, CountMismatchNamesLineAndColumn) {
  auto dir = temp_folder();
  auto short_path = write_text(
      dir / "short.asc", "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n0 1 2\n3 4\n");
  try {
    read(short_path, {});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short.asc:7:"), std::string::npos) << e.what();
  }
  auto long_path = write_text(
      dir / "long.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n0 1\n2 3\n4\n");
  try {
    read(long_path, {});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("long.asc:8:1"), std::string::npos) << e.what();
  }
}

const char* kTetraObj =
    "v 0 0 0\nv 1 0 0\nv 0 0 1\nv 0 1 0\n"
    "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";

TEST(Meshes, ObjPlyOffAndBothStlKinds) {
  auto dir = temp_folder();
  EXPECT_EQ(read(write_text(dir / "t.obj", kTetraObj), {}).mesh.face_sizes.size(), 4u);
  EXPECT_EQ(read(write_text(dir / "t.off",
                            "OFF\n4 4 0\n0 0 0\n1 0 0\n0 0 1\n0 1 0\n"
                            "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n"),
                 {})
                .mesh.face_sizes.size(),
            4u);
  // What the check of each face's corner count walks past as OpenMesh reads it: a blank line,
  // colours (COFF: a vertex's and a face's, on the rest of their lines), a quad, a face's
  // indices across lines, and normals (NOFF).
  const std::string coff =
      "COFF\n5 3 0\n\n0 0 0 255 0 0\n1 0 0\n0 0 1\n1 0 1\n0 1 0\n"
      "4 0 2 3 1 0.5 0.5 0.5\n3 0 1\n 4\n3 1 3 4\n";
  EXPECT_EQ(read(write_text(dir / "c.off", coff), {}).mesh.face_sizes.size(), 3u);
  const std::string noff =
      "NOFF\n4 4 0\n0 0 0 0 1 0\n1 0 0 0 1 0\n0 0 1 0 1 0\n0 1 0 0 1 0\n"
      "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";
  EXPECT_EQ(read(write_text(dir / "n.off", noff), {}).mesh.face_sizes.size(), 4u);
  try {
    read(write_text(dir / "big.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0 1\n4 0 1 2 0\n"), {});
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.off:6:1: face 1 has '4' corners"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read(write_text(dir / "t.ply",
                            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 0 1\n3 0 1 2\n"),
                 {})
                .mesh.face_sizes.size(),
            1u);
  EXPECT_EQ(read(write_text(dir / "a.stl",
                            "solid t\nfacet normal 0 1 0\nouter loop\nvertex 0 0 0\n"
                            "vertex 0 0 1\nvertex 1 0 0\nendloop\nendfacet\nendsolid t\n"),
                 {})
                .mesh.face_sizes.size(),
            1u);
  // Binary STL: 80-byte header, count, then 50 bytes a triangle.
  std::string bin(80, ' ');
  auto put = [&](const void* p, size_t n) { bin.append(static_cast<const char*>(p), n); };
  uint32_t count = 2;
  put(&count, 4);
  float tris[2][12] = {{0, 1, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0}, {0, 1, 0, 1, 0, 0, 0, 0, 1, 1, 0, 1}};
  uint16_t attr = 0;
  for (auto& t : tris) put(t, 48), put(&attr, 2);
  EXPECT_EQ(read(write_text(dir / "b.stl", bin), {}).mesh.face_sizes.size(), 2u);
}

TEST(Meshes, ZUpIsTurnedToYUp) {
  auto dir = temp_folder();
  TerrainSettings t;
  t.up = UpAxis::Z;
  TerrainData d = read(write_text(dir / "z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 5\nf 1 2 3\n"), t);
  EXPECT_FLOAT_EQ(d.mesh.positions[2].y, 5);   // z became height
  EXPECT_FLOAT_EQ(d.mesh.positions[2].z, -1);  // y became -z (north)
}

TEST(Meshes, NaNNoFacesAndDegenerateFaces) {
  auto dir = temp_folder();
  try {
    read(write_text(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 1\nf 1 2 3\n"), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.obj:3:5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read(write_text(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\n"), {}), InputError);
  // One good triangle and one with all three vertices on a line.
  TerrainData d = read(write_text(dir / "deg.obj",
                                  "v 0 0 0\nv 1 0 0\nv 0 0 1\nv 2 0 0\n"
                                  "f 1 3 2\nf 1 2 4\n"),
                       {});
  EXPECT_EQ(d.mesh.face_sizes.size(), 1u);
  EXPECT_EQ(d.degenerate_faces_removed, 1u);
}

TEST(Registry, DuplicateExtensionIsRefusedAndUnknownIsAnInputError) {
  TerrainReaderRegistry r = builtin_terrain_readers();
  EXPECT_THROW(r.add({"again", {".png"}, nullptr}), Failure);
  EXPECT_THROW(read_terrain(r, settings_for("x.xyz"), Log()), InputError);
}

TEST(Terrain, GridTriangulatesToTwoTrianglesPerCellWithEdges) {
  auto dir = temp_folder();
  TerrainSettings t = settings_for(
      write_image(dir / "g.tif", 4, 3, OIIO::TypeDesc::FLOAT, std::vector<float>(12, 1.0f)));
  Terrain terrain = load_terrain(builtin_terrain_readers(), t, Log());
  EXPECT_EQ(terrain.mesh.triangles.size(), 3u * 2u * 2u);
  // Euler on a disc: E = V + F - 1; borders: 2 * (3 + 2) edges.
  EXPECT_EQ(terrain.edges.size(), 12u + 12u - 1u);
  size_t border = 0;
  for (const MeshEdge& e : terrain.edges) border += e.f1 < 0;
  EXPECT_EQ(border, 10u);
  for (const V3f& n : terrain.mesh.face_normals) EXPECT_NEAR(n.y, 1.0f, 1e-6);  // facing up
}

}  // namespace
}  // namespace tsun
