// The shadow map on disk (view/shadow_cache.h): the map read back lights every point as the map
// made does, to the bit; a damaged or foreign file is never used; the key follows the terrain,
// the light and the size.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "log_lines.h"
#include "test_files.h"
#include "test_meshes.h"
#include "tsun/view/shadow_cache.h"

namespace tsun {
namespace {
namespace fs = std::filesystem;

TriangleMesh hills() {
  return testing::height_field(65, 2.0f, [](float x, float z) {
    return 12 * std::sin(x * 0.09f) * std::cos(z * 0.07f) + 0.05f * x;
  });
}

void expect_same_light(const ShadowMap& a, const ShadowMap& b) {
  ASSERT_EQ(a.depths().width(), b.depths().width());
  ASSERT_EQ(a.depths().height(), b.depths().height());
  EXPECT_EQ(std::memcmp(a.depths().data(), b.depths().data(), a.depths().size() * sizeof(float)),
            0);
  const V3d up(0, 1, 0);
  for (double x = -60; x <= 60; x += 1.3)
    for (double z = -60; z <= 60; z += 2.9)
      for (double y : {-10.0, 0.0, 8.0})
        ASSERT_EQ(a.lit(V3d(x, y, z), up), b.lit(V3d(x, y, z), up)) << x << "," << y << "," << z;
}

TEST(ShadowCache, ReadsBackTheMapItMadeToTheBit) {
  const fs::path dir = testing::temp_folder();
  const TriangleMesh mesh = hills();
  const V3d light(0.6, 0.5, -0.3);
  const ShadowMap made(mesh, light, 256);
  testing::LogLines said;
  const auto first = cached_shadow_map(mesh, light, 256, dir.string(), said.log());
  expect_same_light(*first, made);
  const auto second = cached_shadow_map(mesh, light, 256, dir.string(), said.log());
  expect_same_light(*second, made);
  ASSERT_EQ(said.info.size(), 2u);
  EXPECT_NE(said.info[0].find("making the shadow map"), std::string::npos) << said.info[0];
  EXPECT_NE(said.info[1].find("shadow map from"), std::string::npos) << said.info[1];
  EXPECT_TRUE(said.warnings.empty());
}

TEST(ShadowCache, ADamagedOrForeignFileIsNeverUsed) {
  const fs::path dir = testing::temp_folder();
  const TriangleMesh mesh = hills();
  const V3d light(0.6, 0.5, -0.3);
  const uint64_t key = shadow_cache_key(mesh, light, 128);
  const std::string path = shadow_cache_path(dir.string(), key);
  const ShadowMap made(mesh, light, 128);
  fs::create_directories(dir);
  write_shadow_cache(path, key, made);
  ASSERT_EQ(read_shadow_cache(path, key).state, CacheState::Valid);
  const auto size = fs::file_size(path);
  testing::flip_bits(path, std::streamoff(size - 40), 0x04);  // one bit of a depth
  ShadowCacheRead r = read_shadow_cache(path, key);
  EXPECT_EQ(r.state, CacheState::Corrupt);
  EXPECT_NE(r.why.find("checksum"), std::string::npos) << r.why;
  testing::LogLines said;
  expect_same_light(*cached_shadow_map(mesh, light, 128, dir.string(), said.log()), made);
  ASSERT_EQ(said.warnings.size(), 1u);
  EXPECT_NE(said.warnings[0].find("corrupt"), std::string::npos) << said.warnings[0];
  EXPECT_EQ(read_shadow_cache(path, key).state, CacheState::Valid);
  fs::resize_file(path, size - 8);
  EXPECT_EQ(read_shadow_cache(path, key).state, CacheState::Corrupt);
  write_shadow_cache(path, key + 1, made);
  EXPECT_EQ(read_shadow_cache(path, key).state, CacheState::Stale);
  std::ofstream(path, std::ios::binary) << "not a shadow map";
  EXPECT_EQ(read_shadow_cache(path, key).state, CacheState::Corrupt);
  EXPECT_EQ(read_shadow_cache((dir / "none.tshadow").string(), key).state, CacheState::Missing);
}

TEST(ShadowCache, TheKeyFollowsTheTerrainTheLightAndTheSize) {
  TriangleMesh mesh = hills();
  const V3d light(0.6, 0.5, -0.3);
  const uint64_t key = shadow_cache_key(mesh, light, 256);
  EXPECT_EQ(shadow_cache_key(mesh, light, 256), key);
  EXPECT_NE(shadow_cache_key(mesh, light, 257), key);
  EXPECT_NE(shadow_cache_key(mesh, V3d(0.6, 0.5, -0.30001), 256), key);
  TriangleMesh moved = mesh;
  moved.positions[moved.positions.size() / 2].y += 0.01f;
  EXPECT_NE(shadow_cache_key(moved, light, 256), key);
  TriangleMesh turned = mesh;
  std::swap(turned.triangles[7][0], turned.triangles[7][1]);
  EXPECT_NE(shadow_cache_key(turned, light, 256), key);
}

TEST(ShadowCache, AFolderThatCannotBeWrittenCostsTimeNotTheMap) {
  const fs::path dir = testing::temp_folder();
  fs::create_directories(dir);
  std::ofstream(dir / "a-file") << "x";
  const TriangleMesh mesh = hills();
  const V3d light(0.6, 0.5, -0.3);
  testing::LogLines said;
  const auto map = cached_shadow_map(mesh, light, 64, (dir / "a-file" / "c").string(), said.log());
  expect_same_light(*map, ShadowMap(mesh, light, 64));
  ASSERT_EQ(said.warnings.size(), 1u);
  EXPECT_NE(said.warnings[0].find("made for this process only"), std::string::npos);
}

}  // namespace
}  // namespace tsun
