#include "tsun/terrain/subdivision.h"

#include <gtest/gtest.h>

#include "tsun/core/error.h"
#include "tsun/scene/scene.h"

namespace tsun {
namespace {

PolygonMesh grid(int n) {
  PolygonMesh m;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) m.positions.emplace_back(float(c), float((r * c) % 3), float(r));
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      m.face_sizes.push_back(4);
      m.face_indices.insert(m.face_indices.end(),
                            {r * n + c, (r + 1) * n + c, (r + 1) * n + c + 1, r * n + c + 1});
    }
  return m;
}

TEST(Subdivision, CatmarkMultipliesFacesByFourAndPinsCorners) {
  TerrainSettings t;
  t.subdivision_level = 2;
  PolygonMesh m = grid(4);
  PolygonMesh out = subdivide(m, t);
  EXPECT_EQ(out.face_sizes.size(), m.face_sizes.size() * 16);
  EXPECT_TRUE(out.all_quads());
  for (V3f corner : {m.positions[0], m.positions[3], m.positions[12], m.positions[15]}) {
    bool found = false;
    for (const V3f& p : out.positions) found = found || (p - corner).length() < 1e-5f;
    EXPECT_TRUE(found) << corner;
  }
}

TEST(Subdivision, LoopForTrianglesAndRefusedForQuads) {
  PolygonMesh tri;
  tri.positions = {V3f(0, 0, 0), V3f(1, 0, 0), V3f(0, 0, 1), V3f(1, 1, 1)};
  tri.face_sizes = {3, 3};
  tri.face_indices = {0, 2, 1, 1, 2, 3};
  TerrainSettings t;
  t.subdivision_level = 3;
  PolygonMesh out = subdivide(tri, t);
  EXPECT_EQ(out.face_sizes.size(), 2u * 64u);
  EXPECT_TRUE(out.all_triangles());
  t.subdivision_scheme = SubdivisionScheme::Loop;
  EXPECT_THROW(subdivide(grid(3), t), InputError);
}

TEST(Subdivision, PredictsMemoryAndRefusesPastTheLimit) {
  PolygonMesh m = grid(50);
  EXPECT_NEAR(predict_subdivision_bytes(m, 2) / predict_subdivision_bytes(m, 1), 4.0, 0.5);
  TerrainSettings t;
  t.subdivision_level = 6;
  t.subdivision_max_memory_mb = 10;
  try {
    subdivide(m, t);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_memory_mb"), std::string::npos);
  }
  EXPECT_EQ(subdivide(m, TerrainSettings()).face_sizes.size(), m.face_sizes.size());  // level 0
}

}  // namespace
}  // namespace tsun
