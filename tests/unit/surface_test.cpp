// The surface analysis (thesis 7.3) on analytic shapes: streamlines down a cone, parallel on a
// plane, ending in a bowl; ridge faces on a roof; determinism; degenerate meshes.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>

#include "test_meshes.h"
#include "tsun/surface/analysis.h"
#include "tsun/surface/topology.h"

namespace tsun {
namespace {

using testing::height_field;

// Angle in degrees between a streamline's first segment and the downhill direction of the
// shape at its seed (given as a horizontal direction).
template <typename Downhill>
double worst_angle(const SurfaceAnalysis& a, const TriangleMesh& mesh, Downhill&& downhill,
                   double skip_radius = 0) {
  double worst = 0;
  for (size_t s = 0; s < a.streamline_count(); ++s) {
    if (a.segments(s) == 0) continue;
    const std::vector<V3f> line = trace_streamline(a, mesh, s);
    if (line.size() < 2) continue;
    const V3f p0 = line[0], p1 = line[1];
    if (std::hypot(p0.x, p0.z) < skip_radius) continue;
    const V3f d = p1 - p0;
    const V2f want = downhill(p0.x, p0.z), got(d.x, d.z);
    if (got.length() < 1e-6f) continue;
    const double c = std::clamp(double(got.dot(want) / (got.length() * want.length())), -1.0, 1.0);
    worst = std::max(worst, std::acos(c) * 180 / M_PI);
  }
  return worst;
}

TEST(Surface, ConeStreamlinesRunStraightDownItsSlope) {
  // A cone: height falls linearly with the distance from its axis.
  TriangleMesh cone = height_field(81, 1, [](float x, float z) { return 40 - std::hypot(x, z); });
  SurfaceParams p;
  p.alpha = 1;  // gravity alone
  SurfaceAnalysis a = analyse_surface(cone, p);
  auto outwards = [](float x, float z) { return V2f(x, z); };
  EXPECT_LT(worst_angle(a, cone, outwards, 3), 5.0);
  // With the curvature directions mixed in (the cone's least curvature runs down its
  // generators too), still down the slope.
  p.alpha = 0.5f;
  SurfaceAnalysis b = analyse_surface(cone, p);
  EXPECT_LT(worst_angle(b, cone, outwards, 3), 10.0);
  EXPECT_GT(b.average_segments, 3);
}

TEST(Surface, PlaneStreamlinesAreParallel) {
  TriangleMesh plane = height_field(41, 1, [](float x, float z) { return 0.3f * x + 0.1f * z; });
  SurfaceAnalysis a = analyse_surface(plane, SurfaceParams{});
  auto downhill = [](float, float) { return V2f(-0.3f, -0.1f); };
  EXPECT_LT(worst_angle(a, plane, downhill), 1.0);
  // Every streamline ends at the border: nothing on a plane stops it.
  for (size_t s = 0; s < a.streamline_count(); s += 37) {
    const V3f end = trace_streamline(a, plane, s).back();
    EXPECT_TRUE(std::abs(std::abs(end.x) - 20) < 1e-3 || std::abs(std::abs(end.z) - 20) < 1e-3)
        << end.x << "," << end.z;
  }
}

TEST(Surface, RoofRidgeFacesAreThoseAlongTheCrest) {
  // Two planes meeting at x = 0: the crest. Streamlines run away from it on both sides, so
  // only the faces with an edge on the crest are crossed by their own streamline alone; every
  // other face has some streamline coming down into it.
  const int n = 41;
  TriangleMesh roof = height_field(n, 1, [](float x, float) { return 20 - std::abs(x); });
  SurfaceParams p;
  p.alpha = 1;
  p.ridge_threshold = 1;  // the thesis's S_threshold: only the faces on the crest
  SurfaceAnalysis a = analyse_surface(roof, p);
  size_t ridge = 0;
  for (size_t f = 0; f < roof.triangles.size(); ++f) {
    float xmin = 1e9f, xmax = -1e9f, zmin = 1e9f, zmax = -1e9f;
    int on_line = 0;
    for (int v : roof.triangles[f]) {
      xmin = std::min(xmin, roof.positions[v].x), xmax = std::max(xmax, roof.positions[v].x);
      zmin = std::min(zmin, roof.positions[v].z), zmax = std::max(zmax, roof.positions[v].z);
      on_line += std::abs(roof.positions[v].x) < 1e-3f;
    }
    const bool on_crest = on_line == 2;  // an edge along the crest
    // Faces at the roof's edges are never ridges (BorderAndFlatFacesAreNotRidges); faces beside
    // them may count only their own streamline too, so they are not checked.
    const bool at_border = std::abs(xmin + 20) < 1e-3 || std::abs(xmax - 20) < 1e-3 ||
                           std::abs(zmin + 20) < 1e-3 || std::abs(zmax - 20) < 1e-3;
    if (!at_border)
      EXPECT_EQ(bool(a.ridge[f]), on_crest) << "face " << f << " x " << xmin << ".." << xmax;
    ridge += a.ridge[f];
  }
  EXPECT_GE(ridge, size_t(2 * (n - 3)));
}

// Faces on the mesh's edge, where nothing flows in from beyond, and exactly flat faces, whose
// streamline goes nowhere, each count one streamline (S_total = 1) but are not ridges: lotus-leaf
// and Mi-dot would otherwise paint along a DEM's edges and on its lakes.
TEST(Surface, BorderAndFlatFacesAreNotRidges) {
  const int n = 41;
  // A flat-topped hill with a lake: level at 10 inside |x|, |z| < 6, sloping away outside.
  TriangleMesh mesa = height_field(n, 1, [](float x, float z) {
    return std::min(10.0f, 16 - std::max(std::abs(x), std::abs(z)));
  });
  SurfaceParams p;
  p.alpha = 1;
  SurfaceAnalysis a = analyse_surface(mesa, p);
  const MeshTopology topo = build_topology(mesa);
  size_t border = 0, flat = 0, ridge = 0;
  for (size_t f = 0; f < mesa.triangles.size(); ++f) {
    const auto& t = mesa.triangles[f];
    const bool is_border = topo.across[f][0] < 0 || topo.across[f][1] < 0 || topo.across[f][2] < 0;
    const bool is_flat = mesa.positions[t[0]].y == 10 && mesa.positions[t[1]].y == 10 &&
                         mesa.positions[t[2]].y == 10;
    border += is_border, flat += is_flat, ridge += a.ridge[f];
    if (is_border || is_flat) {
      EXPECT_FALSE(a.ridge[f]) << "face " << f << (is_border ? " on the border" : " flat");
    }
  }
  EXPECT_GT(border, size_t(100));
  EXPECT_GT(flat, size_t(100));
  // The plateau's rim still makes ridges: streamlines leave it on every side.
  EXPECT_GT(ridge, size_t(0));
}

TEST(Surface, BowlStreamlinesEndAtTheBottom) {
  TriangleMesh bowl = height_field(61, 1, [](float x, float z) { return 0.02f * (x * x + z * z); });
  SurfaceParams p;
  p.alpha = 1;
  SurfaceAnalysis a = analyse_surface(bowl, p);
  size_t checked = 0;
  for (size_t s = 0; s < a.streamline_count(); s += 13) {
    const std::vector<V3f> line = trace_streamline(a, bowl, s);
    const V3f seed = line.front(), end = line.back();
    if (std::hypot(seed.x, seed.z) < 8 || std::hypot(seed.x, seed.z) > 28) continue;
    EXPECT_LT(std::hypot(end.x, end.z), 3.0) << "from " << seed.x << "," << seed.z;
    ++checked;
  }
  EXPECT_GT(checked, 50u);
}

// The progress a long analysis reports (tsun prepare's --progress): rising, one call at a time,
// ending at 1, and nothing it reports changes what is analysed.
TEST(Surface, ProgressRisesToOneAndChangesNothing) {
  TriangleMesh terrain = testing::bumpy_grid(60, 1, 6, 3);
  const SurfaceAnalysis quiet = analyse_surface(terrain, SurfaceParams{});
  std::vector<double> heard;
  const SurfaceAnalysis told =
      analyse_surface(terrain, SurfaceParams{}, [&](double done) { heard.push_back(done); });
  ASSERT_GE(heard.size(), 4u);  // the set-up, a smoothing pass, the streamlines, the end
  EXPECT_GT(heard.front(), 0.0);
  for (size_t i = 1; i < heard.size(); ++i) EXPECT_GT(heard[i], heard[i - 1]) << i;
  EXPECT_EQ(heard.back(), 1.0);
  EXPECT_EQ(quiet.point_count, told.point_count);
  EXPECT_EQ(quiet.crossings, told.crossings);
  EXPECT_EQ(quiet.ridge, told.ridge);
  EXPECT_EQ(quiet.level, told.level);
  EXPECT_TRUE(quiet.field == told.field);
}

TEST(Surface, SameAnalysisForOneAndTwoThreads) {
  TriangleMesh terrain = testing::bumpy_grid(60, 1, 6, 3);
  auto analyse = [&](int threads) {
    SurfaceAnalysis a;
    tbb::task_arena(threads).execute([&] { a = analyse_surface(terrain, SurfaceParams{}); });
    return a;
  };
  SurfaceAnalysis one = analyse(1), two = analyse(2);
  EXPECT_EQ(one.point_count, two.point_count);
  EXPECT_EQ(one.crossings, two.crossings);
  for (size_t s = 0; s < one.streamline_count(); s += 7)
    EXPECT_TRUE(trace_streamline(one, terrain, s) == trace_streamline(two, terrain, s));
  EXPECT_EQ(one.ridge, two.ridge);
  EXPECT_EQ(one.level, two.level);
  EXPECT_TRUE(one.field == two.field);
}

TEST(Surface, DegenerateNonManifoldAndFlatMeshesFinish) {
  // Flat: no direction anywhere, every streamline is its seed alone, in its own face.
  TriangleMesh flat = height_field(20, 1, [](float, float) { return 0.0f; });
  SurfaceAnalysis a = analyse_surface(flat, SurfaceParams{});
  EXPECT_EQ(a.average_segments, 1);
  for (size_t s = 0; s < a.streamline_count(); ++s) {
    ASSERT_EQ(a.point_count[s], 1u);
    ASSERT_EQ(trace_streamline(a, flat, s).size(), 1u);
  }
  // Non-manifold: a third face on an edge that already has two.
  TriangleMesh m = height_field(10, 1, [](float x, float z) { return 0.1f * x * z; });
  m.positions.push_back(V3f(0, 5, 0));
  m.triangles.push_back({m.triangles[0][0], m.triangles[0][1], int(m.positions.size() - 1)});
  m.face_normals.push_back(V3f(0, 0, 1));
  m.vertex_normals.push_back(V3f(0, 1, 0));
  SurfaceAnalysis b = analyse_surface(m, SurfaceParams{});
  EXPECT_EQ(b.skipped_faces, 1u);
  EXPECT_EQ(b.streamline_count(), m.triangles.size());
  // A field that turns round and round (a saddle with a tiny step limit) stops at the limit.
  SurfaceParams p;
  p.max_segments = 3;
  SurfaceAnalysis c = analyse_surface(testing::bumpy_grid(30, 1, 4, 9), p);
  for (size_t s = 0; s < c.streamline_count(); ++s) EXPECT_LE(c.segments(s), 3u);
}

}  // namespace
}  // namespace tsun

#include <filesystem>
#include <fstream>

#include "test_files.h"
#include "tsun/scene/camera.h"
#include "tsun/surface/surface_cache.h"

#include <sys/stat.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdlib>

namespace tsun {
namespace {

TEST(SurfaceCache, RoundTripsExactlyAndCatchesAFlippedByte) {
  auto dir = testing::temp_folder();
  TriangleMesh terrain = testing::bumpy_grid(40, 1, 5, 2);
  const SurfaceParams params;
  const SurfaceAnalysis a = analyse_surface(terrain, params);
  const uint64_t key = surface_cache_key(terrain, params);
  const std::string path = (dir / "s.tsurf").string();
  write_surface_cache(path, key, a);
  CacheRead r = read_surface_cache(path, key);
  ASSERT_EQ(r.state, CacheState::Valid) << r.why;
  EXPECT_TRUE(r.analysis.field == a.field);
  EXPECT_EQ(r.analysis.point_count, a.point_count);
  EXPECT_EQ(r.analysis.topology.across, a.topology.across);
  EXPECT_EQ(r.analysis.topology.ring, a.topology.ring);
  // Prepared with the mesh, it walks every streamline to the same points as the analysis.
  prepare_tracing(r.analysis, terrain);
  for (size_t s = 0; s < a.streamline_count(); ++s) {
    const std::vector<V3f> line = trace_streamline(r.analysis, terrain, s);
    ASSERT_EQ(line.size(), a.point_count[s]) << s;
    ASSERT_TRUE(line == trace_streamline(a, terrain, s)) << s;
  }
  EXPECT_EQ(r.analysis.crossings, a.crossings);
  EXPECT_EQ(r.analysis.crossed, a.crossed);
  EXPECT_EQ(r.analysis.ridge, a.ridge);
  EXPECT_EQ(r.analysis.level, a.level);
  EXPECT_EQ(r.analysis.average_segments, a.average_segments);
  EXPECT_EQ(r.analysis.lod_levels, a.lod_levels);
  // Another terrain or other parameters: stale, not corrupt.
  SurfaceParams other = params;
  other.alpha = 0.7f;
  EXPECT_EQ(read_surface_cache(path, surface_cache_key(terrain, other)).state, CacheState::Stale);
  // One flipped byte anywhere past the header, or a missing tail: corrupt.
  std::string bytes = testing::read_bytes(path);
  for (size_t at : {size_t(200), bytes.size() / 2, bytes.size() - 3}) {
    std::string bad = bytes;
    bad[at] = char(bad[at] ^ 0x10);
    testing::write_text(dir / "bad.tsurf", bad);
    CacheRead c = read_surface_cache((dir / "bad.tsurf").string(), key);
    EXPECT_EQ(c.state, CacheState::Corrupt) << "byte " << at;
  }
  testing::write_text(dir / "short.tsurf", bytes.substr(0, bytes.size() - 100));
  EXPECT_EQ(read_surface_cache((dir / "short.tsurf").string(), key).state, CacheState::Corrupt);
  testing::write_text(dir / "junk.tsurf", "not a cache");
  EXPECT_EQ(read_surface_cache((dir / "junk.tsurf").string(), key).state, CacheState::Corrupt);
  EXPECT_EQ(read_surface_cache((dir / "none.tsurf").string(), key).state, CacheState::Missing);
}

// A cache whose checksum matches but whose fields are unsound (anyone can write one with the
// right key) is corrupt, never indexed: each of these read out of bounds before.
TEST(SurfaceCache, EveryFieldIsValidatedNotOnlyTheChecksum) {
  auto dir = testing::temp_folder();
  TriangleMesh terrain = testing::bumpy_grid(20, 1, 5, 2);
  const SurfaceParams params;
  const SurfaceAnalysis good = analyse_surface(terrain, params);
  const uint64_t key = surface_cache_key(terrain, params);
  const std::string path = (dir / "s.tsurf").string();
  write_surface_cache(path, key, good);
  EXPECT_EQ(read_surface_cache(path, key, terrain.triangles.size()).state, CacheState::Valid);
  // Made for another face count than the terrain has.
  EXPECT_EQ(read_surface_cache(path, key, terrain.triangles.size() + 1).state, CacheState::Corrupt);
  ASSERT_GT(good.streamline_count(), 3u);
  // Made for another vertex count.
  EXPECT_EQ(
      read_surface_cache(path, key, terrain.triangles.size(), terrain.positions.size() + 1).state,
      CacheState::Corrupt);
  auto expect_corrupt = [&](const char* what, auto&& spoil) {
    SurfaceAnalysis a = good;
    spoil(a);
    write_surface_cache(path, key, a);
    const CacheRead r =
        read_surface_cache(path, key, terrain.triangles.size(), terrain.positions.size());
    EXPECT_EQ(r.state, CacheState::Corrupt) << what;
  };
  expect_corrupt("ring offsets go backwards", [](SurfaceAnalysis& a) {
    a.topology.ring_start[1] = a.topology.ring_start[2] + 1;
  });
  expect_corrupt("first ring offset not 0",
                 [](SurfaceAnalysis& a) { a.topology.ring_start[0] = 1; });
  expect_corrupt("a ring vertex past the mesh", [&](SurfaceAnalysis& a) {
    a.topology.ring[3] = int32_t(terrain.positions.size());
  });
  expect_corrupt("a neighbour past the faces", [&](SurfaceAnalysis& a) {
    a.topology.across[2][1] = int32_t(terrain.triangles.size());
  });
  expect_corrupt("a negative neighbour", [](SurfaceAnalysis& a) { a.topology.across[2][0] = -5; });
  expect_corrupt("face flag", [](SurfaceAnalysis& a) { a.topology.face_ok[1] = 2; });
  expect_corrupt("a streamline without its seed", [](SurfaceAnalysis& a) { a.point_count[4] = 0; });
  expect_corrupt("more faces than max_segments",
                 [](SurfaceAnalysis& a) { a.crossed[4] = uint32_t(a.max_segments + 9); });
  expect_corrupt("max_segments", [](SurfaceAnalysis& a) { a.max_segments = 0; });
  expect_corrupt("level past the tree",
                 [](SurfaceAnalysis& a) { a.level[0] = uint8_t(a.lod_levels + 1); });
  expect_corrupt("lod depth", [](SurfaceAnalysis& a) { a.lod_levels = 40; });
  expect_corrupt("lod size", [](SurfaceAnalysis& a) { a.lod_size = NAN; });
  expect_corrupt("ridge flag", [](SurfaceAnalysis& a) { a.ridge[0] = 7; });
  expect_corrupt("a NaN direction", [](SurfaceAnalysis& a) { a.field[0].x = NAN; });
}

// Without $TSUN_CACHE_DIR and $HOME, the cache folder is the user's own, 0700, not a folder
// of /tmp that every user shares.
TEST(SurfaceCache, TheFallbackFolderIsPrivate) {
  const char* home = std::getenv("HOME");
  const char* dir = std::getenv("TSUN_CACHE_DIR");
  const std::string saved_home = home ? home : "", saved_dir = dir ? dir : "";
  unsetenv("HOME");
  unsetenv("TSUN_CACHE_DIR");
  const std::filesystem::path path = surface_cache_path("", 42);
  if (!saved_home.empty()) setenv("HOME", saved_home.c_str(), 1);
  if (!saved_dir.empty()) setenv("TSUN_CACHE_DIR", saved_dir.c_str(), 1);
  const std::filesystem::path folder = path.parent_path();
  EXPECT_NE(folder, std::filesystem::temp_directory_path() / "tsun-cache");
  struct stat st {};
  ASSERT_EQ(::lstat(folder.c_str(), &st), 0) << folder;
  EXPECT_TRUE(S_ISDIR(st.st_mode));
  EXPECT_EQ(st.st_uid, ::geteuid());
  EXPECT_EQ(st.st_mode & 077, 0u) << std::oct << st.st_mode;
}

TEST(SurfaceLod, ComingCloserAddsStreamlinesAndKeepsScreenDensityEven) {
  TriangleMesh terrain = testing::bumpy_grid(200, 1, 6, 5);
  const SurfaceAnalysis a = analyse_surface(terrain, SurfaceParams{});
  std::vector<uint8_t> chosen_before;
  size_t last = 0;
  for (double back : {400.0, 250.0, 150.0, 90.0}) {
    // Dolly in along the view direction: every seed gets closer.
    CameraPose pose;
    pose.position = V3d(100, 60 + back * 0.5, 100 + back);
    pose.look_at = V3d(100, 0, 100);
    pose.fov = 40;
    ViewCamera camera(pose, 640, 360, 0.01);
    std::vector<uint8_t> chosen(a.streamline_count());
    size_t count = 0;
    for (size_t s = 0; s < chosen.size(); ++s)
      count += chosen[s] = lod_selects(a, terrain, s, camera, 12);
    // The nearer the more; a streamline chosen before stays, but for the few whose face is now
    // seen at a more grazing angle (the spacing allows for foreshortening). These dolly steps
    // are large (the distance shrinks by up to 40%); a frame's step is far smaller.
    size_t before = 0, popped = 0;
    for (size_t s = 0; s < chosen_before.size(); ++s)
      if (chosen_before[s]) ++before, popped += !chosen[s];
    EXPECT_LE(50 * popped, before) << popped << " of " << before << " popped out";
    EXPECT_GT(count, last);
    last = count;
    chosen_before = chosen;
  }
  // From one camera, far seeds are chosen more sparsely than near ones: compare the share
  // chosen among the nearest and the farthest fifth of the seeds.
  CameraPose pose;
  pose.position = V3d(100, 40, 260);
  pose.look_at = V3d(100, 0, 100);
  ViewCamera camera(pose, 640, 360, 0.01);
  std::vector<std::pair<double, bool>> by_distance;
  for (size_t s = 0; s < a.streamline_count(); ++s)
    by_distance.emplace_back((to_d(streamline_seed(terrain, s)) - camera.position()).length(),
                             lod_selects(a, terrain, s, camera, 12));
  std::sort(by_distance.begin(), by_distance.end());
  const size_t fifth = by_distance.size() / 5;
  double near = 0, far = 0;
  for (size_t i = 0; i < fifth; ++i)
    near += by_distance[i].second, far += by_distance[by_distance.size() - 1 - i].second;
  EXPECT_GT(near, 1.5 * far);
  // Deterministic: the analysis made again on one thread (the first ran on all) gives the same
  // levels and the same choice for every streamline from a camera made afresh.
  SurfaceAnalysis one_thread;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one_thread = analyse_surface(terrain, SurfaceParams{});
  }
  ASSERT_EQ(one_thread.streamline_count(), a.streamline_count());
  EXPECT_EQ(one_thread.level, a.level);
  const ViewCamera again(pose, 640, 360, 0.01);
  size_t differ = 0;
  for (size_t s = 0; s < a.streamline_count(); ++s)
    differ +=
        lod_selects(a, terrain, s, camera, 12) != lod_selects(one_thread, terrain, s, again, 12);
  EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace tsun

#include "tsun/style/streamline_strokes.h"

namespace tsun {
namespace {

TEST(StyleRegion, HeightSlopeRidgeAndMaskLimitWhereAStylePaints) {
  TriangleMesh m =
      testing::height_field(41, 1, [](float x, float z) { return 20 - std::abs(x) + 0 * z; });
  SurfaceParams p;
  p.alpha = 1;
  SurfaceAnalysis a = analyse_surface(m, p);
  auto count = [&](const Region& r) {
    size_t n = 0;
    for (size_t f = 0; f < m.triangles.size(); ++f) n += r.contains(a, m, f);
    return n;
  };
  const size_t all = count(Region{});
  EXPECT_EQ(all, m.triangles.size());
  Region high;
  high.min_height = 10;  // |x| <= 10: the middle half
  EXPECT_NEAR(double(count(high)) / all, 0.5, 0.06);
  Region steep;
  steep.min_slope = 50;  // the roof is 45 degrees everywhere
  EXPECT_EQ(count(steep), 0u);
  Region ridges;
  ridges.ridges_only = true;
  size_t ridge_faces = 0;
  for (uint8_t r : a.ridge) ridge_faces += r;
  EXPECT_EQ(count(ridges), ridge_faces);
  // A mask white on the western half (u < 0.5) only.
  auto mask = std::make_shared<Grid<float>>(8, 8, 0.0f);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 4; ++x) mask->at(x, y) = 1;
  Region west;
  west.mask = mask;
  size_t west_faces = 0;
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const bool in = west.contains(a, m, f);
    west_faces += in;
    const auto& t = m.triangles[f];
    const float cx = (m.positions[t[0]].x + m.positions[t[1]].x + m.positions[t[2]].x) / 3;
    EXPECT_EQ(in, cx < 0) << "face at x " << cx;
  }
  EXPECT_NEAR(double(west_faces) / all, 0.5, 0.01);
}

}  // namespace
}  // namespace tsun
