// The meshed terrain on disk (terrain/terrain_cache.h): read back, it is the terrain
// load_terrain() makes, to the bit, and says the reader's warnings again; a damaged or foreign
// file is never used; the key follows the source's bytes and the settings that shape the mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "log_lines.h"
#include "test_files.h"
#include "tsun/scene/scene.h"
#include "tsun/terrain/terrain_cache.h"

#include <fmt/format.h>

namespace tsun {
namespace {
namespace fs = std::filesystem;
using testing::temp_folder;
using testing::write_text;

// An uneven 41x31 ESRI grid whose header's cell size the settings replace (a warning).
TerrainSettings hills(const fs::path& dir, double cell_size = 25) {
  std::string text = "ncols 41\nnrows 31\nxllcorner 0\nyllcorner 0\ncellsize 30\n";
  for (int r = 0; r < 31; ++r) {
    for (int c = 0; c < 41; ++c)
      text += fmt::format("{:.3f} ", 40 * std::sin(c * 0.3) * std::cos(r * 0.2) + 2.0 * c);
    text += "\n";
  }
  TerrainSettings s;
  s.source = write_text(dir / "hills.asc", text);
  s.cell_size = cell_size;
  s.subdivision_level = 1;
  return s;
}

template <typename V>
bool same_bytes(const V& a, const V& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

void expect_same_terrain(const Terrain& a, const Terrain& b) {
  EXPECT_TRUE(same_bytes(a.mesh.positions, b.mesh.positions));
  EXPECT_TRUE(same_bytes(a.mesh.triangles, b.mesh.triangles));
  EXPECT_TRUE(same_bytes(a.mesh.face_normals, b.mesh.face_normals));
  EXPECT_TRUE(same_bytes(a.mesh.vertex_normals, b.mesh.vertex_normals));
  EXPECT_TRUE(same_bytes(a.edges, b.edges));
  EXPECT_EQ(a.mesh.bounds.min, b.mesh.bounds.min);
  EXPECT_EQ(a.mesh.bounds.max, b.mesh.bounds.max);
  EXPECT_EQ(a.source.format, b.source.format);
  EXPECT_EQ(a.source.grid_columns, b.source.grid_columns);
  EXPECT_EQ(a.source.grid_rows, b.source.grid_rows);
  EXPECT_EQ(a.source.cell_size, b.source.cell_size);
  EXPECT_EQ(a.source.nodata_samples, b.source.nodata_samples);
}

TEST(TerrainCache, ReadsBackTheTerrainLoadingMakesToTheBitWithItsWarnings) {
  const fs::path dir = temp_folder();
  const TerrainSettings s = hills(dir);
  const TerrainReaderRegistry readers = builtin_terrain_readers();
  testing::LogLines loading;
  const Terrain loaded = load_terrain(readers, s, loading.log());
  ASSERT_EQ(loading.warnings.size(), 1u);  // the cell size the settings replace
  ASSERT_GT(loaded.mesh.triangles.size(), 4000u);
  const fs::path cache = dir / "cache";
  testing::LogLines first, second;
  const Terrain made = cached_terrain(readers, s, cache.string(), first.log());
  const Terrain read = cached_terrain(readers, s, cache.string(), second.log());
  EXPECT_FALSE(made.from_cache);
  EXPECT_TRUE(read.from_cache);
  expect_same_terrain(made, loaded);
  expect_same_terrain(read, loaded);
  ASSERT_EQ(first.info.size(), 1u);
  EXPECT_NE(first.info[0].find("making the terrain into"), std::string::npos) << first.info[0];
  ASSERT_EQ(second.info.size(), 1u);
  EXPECT_NE(second.info[0].find("terrain from"), std::string::npos) << second.info[0];
  EXPECT_EQ(first.warnings, loading.warnings);
  EXPECT_EQ(second.warnings, loading.warnings);
  // No folder: loaded, nothing kept.
  testing::LogLines none;
  expect_same_terrain(cached_terrain(readers, s, "", none.log()), loaded);
  EXPECT_TRUE(none.info.empty());
}

TEST(TerrainCache, ADamagedOrForeignFileIsNeverUsed) {
  const fs::path dir = temp_folder();
  const TerrainSettings s = hills(dir);
  const TerrainReaderRegistry readers = builtin_terrain_readers();
  const Terrain loaded = load_terrain(readers, s, Log());
  const uint64_t key = *terrain_cache_key(s);
  fs::create_directories(dir / "c");
  const std::string path = terrain_cache_path((dir / "c").string(), key);
  write_terrain_cache(path, key, loaded, {"a warning"});
  TerrainCacheRead r = read_terrain_cache(path, key);
  ASSERT_EQ(r.state, CacheState::Valid) << r.why;
  EXPECT_EQ(r.warnings, std::vector<std::string>{"a warning"});
  const auto size = fs::file_size(path);
  testing::flip_bits(path, std::streamoff(size - 20), 0x10);  // one bit of an edge
  r = read_terrain_cache(path, key);
  EXPECT_EQ(r.state, CacheState::Corrupt);
  EXPECT_NE(r.why.find("checksum"), std::string::npos) << r.why;
  testing::LogLines said;
  expect_same_terrain(cached_terrain(readers, s, (dir / "c").string(), said.log()), loaded);
  ASSERT_EQ(said.warnings.size(), 2u);  // the corrupt file, then the reader's own
  EXPECT_NE(said.warnings[0].find("corrupt"), std::string::npos) << said.warnings[0];
  EXPECT_EQ(read_terrain_cache(path, key).state, CacheState::Valid);
  fs::resize_file(path, size - 8);
  EXPECT_EQ(read_terrain_cache(path, key).state, CacheState::Corrupt);
  write_terrain_cache(path, key + 1, loaded, {});
  EXPECT_EQ(read_terrain_cache(path, key).state, CacheState::Stale);
  // A file whose checksum holds but whose triangles name a vertex that is not there.
  Terrain broken = loaded;
  broken.mesh.triangles[5][1] = int(broken.mesh.positions.size());
  write_terrain_cache(path, key, broken, {});
  r = read_terrain_cache(path, key);
  EXPECT_EQ(r.state, CacheState::Corrupt);
  EXPECT_NE(r.why.find("vertex or face"), std::string::npos) << r.why;
  std::ofstream(path, std::ios::binary) << "not a terrain";
  EXPECT_EQ(read_terrain_cache(path, key).state, CacheState::Corrupt);
  EXPECT_EQ(read_terrain_cache((dir / "c" / "none.tmesh").string(), key).state,
            CacheState::Missing);
}

TEST(TerrainCache, TheKeyFollowsTheSourcesBytesAndTheSettingsThatShapeTheMesh) {
  const fs::path dir = temp_folder();
  const TerrainSettings s = hills(dir);
  const uint64_t key = *terrain_cache_key(s);
  EXPECT_EQ(*terrain_cache_key(s), key);
  // The same bytes elsewhere are the same terrain.
  TerrainSettings moved = s;
  moved.source = (dir / "elsewhere.asc").string();
  fs::copy_file(s.source, moved.source);
  EXPECT_EQ(*terrain_cache_key(moved), key);
  auto changed = [&](auto change) {
    TerrainSettings t = s;
    change(t);
    return *terrain_cache_key(t) != key;
  };
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.cell_size = 25.001; }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.cell_size.reset(); }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.height_scale = 2; }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.nodata = -9999; }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.up = UpAxis::Z; }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.subdivision_level = 2; }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.subdivision_scheme = SubdivisionScheme::Loop; }));
  EXPECT_TRUE(changed([](TerrainSettings& t) { t.max_memory_mb = 100; }));
  // Where the scene named it does not shape the mesh.
  EXPECT_FALSE(changed([](TerrainSettings& t) { t.source_location = {"x.yaml", 3, 4}; }));
  testing::flip_bits(moved.source, 200, 0x01);
  EXPECT_NE(*terrain_cache_key(moved), key);
  EXPECT_FALSE(terrain_cache_key(TerrainSettings{(dir / "absent.asc").string()}).has_value());
}

}  // namespace
}  // namespace tsun
