// The sample rendered by the real command, small: layers, the recombination rule, the outline,
// determinism, frame patterns, previews, stats and info.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

// Small frames, no previews unless a test asks (the sample's own go under ./out).
const std::string kSmall =
    " --set render.width=320 --set render.height=180 --set output.preview= --progress none";

TEST(Render, SampleFrameHasEveryLayerAndFollowsTheRecombinationRule) {
  auto dir = testing::temp_folder();
  auto out = dir / "f.####.exr";
  Result r = run("render " + sample_scene() + " -f 1 -o " + out.string() + kSmall, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  Exr e = read_exr(dir / "f.0001.exr");
  for (const char* c :
       {"R", "G", "B", "A", "ink.Y", "outline.Y", "water.Y", "luminance.Y", "depth.Z"})
    EXPECT_GE(e.channel(c), 0) << "missing channel " << c;
  EXPECT_EQ(e.spec.width, 320);
  EXPECT_EQ(e.spec.get_string_attribute("tsun:colorSpace"), "ACEScg");
  EXPECT_EQ(e.spec.get_int_attribute("tsun:frame"), 1);
  EXPECT_FALSE(e.spec.get_string_attribute("tsun:sceneHash").empty());
  EXPECT_TRUE(e.spec.find_attribute("worldtocamera"));
  EXPECT_TRUE(e.spec.find_attribute("chromaticities"));
  const Recombination rule = recombination_of(e);
  ASSERT_TRUE(rule.found);
  const int R = e.channel("R"), G = e.channel("G"), B = e.channel("B"), I = e.channel("ink.Y"),
            O = e.channel("outline.Y"), L = e.channel("luminance.Y"), Z = e.channel("depth.Z");
  size_t inked = 0, terrain = 0;
  const size_t n = size_t(e.spec.width) * e.spec.height;
  for (size_t i = 0; i < n; ++i) {
    float k = e.at(i, I);
    ASSERT_NEAR(k, e.at(i, O), 1e-6);  // the only style's layer is all the ink
    ASSERT_NEAR(e.at(i, R), rule.rgb(0, k), 1e-5);
    ASSERT_NEAR(e.at(i, G), rule.rgb(1, k), 1e-5);
    ASSERT_NEAR(e.at(i, B), rule.rgb(2, k), 1e-5);
    ASSERT_GE(e.at(i, L), 0.0f);
    ASSERT_LE(e.at(i, L), 1.0f);
    inked += k > 0.05f;  // a sixth of 1080 lines: a line is a faint pixel or two wide
    terrain += std::isfinite(e.at(i, Z));
  }
  // The outline is lines, not fill and not nothing.
  double coverage = double(inked) / n;
  EXPECT_GT(coverage, 0.005) << coverage;
  EXPECT_LT(coverage, 0.25) << coverage;
  EXPECT_GT(terrain, n / 4);  // the camera sees the terrain
}

TEST(Render, SamePixelsForAnyThreadCount) {
  auto dir = testing::temp_folder();
  ASSERT_EQ(run("render " + sample_scene() + " -f 25 --threads 1 -o " + (dir / "one.exr").string() +
                    kSmall,
                dir)
                .status,
            0);
  ASSERT_EQ(run("render " + sample_scene() + " -f 25 --threads 2 -o " + (dir / "two.exr").string() +
                    kSmall,
                dir)
                .status,
            0);
  Exr a = read_exr(dir / "one.exr"), b = read_exr(dir / "two.exr");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(a.pixels == b.pixels ||
              std::equal(a.pixels.begin(), a.pixels.end(), b.pixels.begin(), [](float x, float y) {
                return x == y || (std::isinf(x) && std::isinf(y));
              }));
}

TEST(Render, ZipBlocksByIsaLAndLibdeflateReadBackToTheSamePixels) {
  // The executable's own compress2 deflates OpenEXR's zip blocks (output/zip_deflate.h): the
  // stats say so, and zip levels on both of its deflaters (ISA-L's 1-3, libdeflate's 4-9)
  // read back (through libz's inflate) to the pixels of the frame written without compression.
  auto dir = testing::temp_folder();
  auto render = [&](const std::string& name, const std::string& compression) {
    Result r = run("render " + sample_scene() + " -f 1 -o " + (dir / (name + ".exr")).string() +
                       kSmall + " --set output.compression=" + compression + " --stats " +
                       (dir / (name + ".json")).string(),
                   dir);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(testing::read_bytes(dir / (name + ".json")));
  };
  const auto stats = render("zip1", "zip:1");
  const std::string deflater = stats["exr_zip_deflater"];
  EXPECT_EQ(deflater.rfind("ISA-L ", 0), 0u) << deflater;
  EXPECT_NE(deflater.find("libdeflate "), std::string::npos) << deflater;
  render("zips", "zips"), render("zip9", "zip:9"), render("none", "none");
  const Exr none = read_exr(dir / "none.exr");
  for (const char* name : {"zip1", "zips", "zip9"}) {
    EXPECT_EQ(read_exr(dir / (std::string(name) + ".exr")).pixels, none.pixels) << name;
    EXPECT_LT(fs::file_size(dir / (std::string(name) + ".exr")), fs::file_size(dir / "none.exr"))
        << name;
  }
}

TEST(Render, FramePatternsPreviewsSkipExistingAndStats) {
  auto dir = testing::temp_folder();
  std::string args = "render " + sample_scene() + " -f 1-2 -o '" + (dir / "s.$F4.exr").string() +
                     "' --preview " + (dir / "s.####.png").string() + " --stats " +
                     (dir / "stats.json").string() +
                     " --set render.width=320 --set render.height=180 --progress none";
  Result r = run(args, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"s.0001.exr", "s.0002.exr", "s.0001.png", "s.0002.png", "stats.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_NE(r.out.find("wrote " + (dir / "s.0002.exr").string()), std::string::npos) << r.out;
  auto png = OIIO::ImageInput::open((dir / "s.0001.png").string());
  ASSERT_TRUE(png);
  EXPECT_EQ(png->spec().get_string_attribute("oiio:ColorSpace"), "sRGB");
  std::string stats = testing::read_bytes(dir / "stats.json");
  for (const char* key :
       {"\"triangles\": 837218", "\"outline\"", "\"peak_memory_mb\"", "\"view\"", "\"coverage\""})
    EXPECT_NE(stats.find(key), std::string::npos) << key;
  // Nothing left behind under a temporary name.
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  // Again with --skip-existing after removing one frame: only that one is rendered.
  fs::remove(dir / "s.0002.exr");
  Result again = run(args + " --skip-existing", dir);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("skipped " + (dir / "s.0001.exr").string()), std::string::npos)
      << again.out;
  EXPECT_NE(again.out.find("wrote " + (dir / "s.0002.exr").string()), std::string::npos)
      << again.out;
}

TEST(Render, StatsGiveEachStylesStrokesWithTheirMedianLengthAndWidth) {
  // Hemp-fiber at its default width and four times as wide: the median width in pixels follows
  // (the points' long semi-axis b); every style's strokes are counted as painted, with a length
  // (their control polylines') and a width; the outline, unchanged, reports the same.
  auto dir = testing::temp_folder();
  auto render = [&](const std::string& name, const std::string& hemp) {
    const fs::path stats = dir / (name + ".json");
    Result r = run("render " + sample_scene() + " -f 1 -o " + (dir / (name + ".exr")).string() +
                       kSmall + " --set 'styles=[{style: outline}, {style: hemp_fiber" + hemp +
                       "}]' --stats " + stats.string(),
                   dir);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(testing::read_bytes(stats))["frames"][0];
  };
  const nlohmann::json thin = render("thin", ""), wide = render("wide", ", width: 6.4");
  for (const nlohmann::json* f : {&thin, &wide})
    for (const char* style : {"outline", "hemp_fiber"}) {
      const nlohmann::json& s = (*f)["styles"][style];
      ASSERT_TRUE(s.is_object()) << style << ": " << f->dump();
      EXPECT_EQ(s["strokes"].get<int>(), (*f)["strokes"][style].get<int>()) << style;
      EXPECT_GT(s["strokes"].get<int>(), 10) << style;
      EXPECT_GT(s["median_length_px"].get<double>(), 2) << style;
      EXPECT_GT(s["median_width_px"].get<double>(), 0) << style;
    }
  const nlohmann::json &a = thin["styles"]["hemp_fiber"], &b = wide["styles"]["hemp_fiber"];
  EXPECT_GT(b["median_width_px"].get<double>(), 2.5 * a["median_width_px"].get<double>());
  EXPECT_EQ(thin["styles"]["outline"], wide["styles"]["outline"]);  // the outline did not change
}

TEST(Render, FarmProgressLines) {
  auto dir = testing::temp_folder();
  Result r = run("render " + sample_scene() + " -f 1 -o " + (dir / "p.exr").string() + kSmall +
                     " --progress alf",
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ALF_PROGRESS 100%\n"), std::string::npos) << r.out;
  // Percent lines for Deadline-style regexes, rising to 100; and none at all by default when
  // stdout is not a terminal (here it is a file).
  Result percent = run("render " + sample_scene() + " -f 1-2 -o " + (dir / "q.####.exr").string() +
                           kSmall + " --progress percent",
                       dir);
  ASSERT_EQ(percent.status, 0) << percent.err;
  std::vector<int> seen;
  for (size_t at = 0; (at = percent.out.find("% done\n", at)) != std::string::npos; ++at) {
    const size_t start = percent.out.rfind('\n', at);
    seen.push_back(std::stoi(percent.out.substr(start == std::string::npos ? 0 : start + 1)));
  }
  ASSERT_GE(seen.size(), 2u) << percent.out;
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end())) << percent.out;
  EXPECT_EQ(seen.back(), 100);
  Result quiet = run("render " + sample_scene() + " -f 1 -o " + (dir / "r.exr").string() +
                         " --set render.width=320 --set render.height=180 --set output.preview=",
                     dir);
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.out.find("% done"), std::string::npos) << quiet.out;
  EXPECT_EQ(quiet.out.find("ALF_PROGRESS"), std::string::npos) << quiet.out;
}

TEST(Render, BareTerrainFileWithDefaults) {
  auto dir = testing::temp_folder();
  std::string dem =
      std::string(TSUN_SOURCE_DIR) + "/samples/li_river/yangshuo_li_river_648x648_u16_feet.png";
  Result r =
      run("render " + dem + " --set terrain.cell_size=90 --set terrain.height_scale=0.3048 -o " +
              (dir / "bare.exr").string() + kSmall,
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  Exr e = read_exr(dir / "bare.exr");
  // The default camera frames the whole terrain: terrain in the middle, paper in the corners.
  const int Z = e.channel("depth.Z");
  EXPECT_TRUE(std::isfinite(e.at(size_t(90) * 320 + 160, Z)));
  EXPECT_TRUE(std::isinf(e.at(0, Z)));
}

TEST(Info, DescribesSceneTerrainAndOutput) {
  auto dir = testing::temp_folder();
  ASSERT_EQ(
      run("render " + sample_scene() + " -f 1 -o " + (dir / "i.exr").string() + kSmall, dir).status,
      0);
  Result exr = run("info " + (dir / "i.exr").string(), dir);
  ASSERT_EQ(exr.status, 0) << exr.err;
  EXPECT_NE(exr.out.find("outline.Y"), std::string::npos) << exr.out;
  EXPECT_NE(exr.out.find("tsun:sceneHash"), std::string::npos) << exr.out;
  Result scene = run("info " + sample_scene(), dir);
  ASSERT_EQ(scene.status, 0) << scene.err;
  EXPECT_NE(scene.out.find("837218 triangles"), std::string::npos) << scene.out;
  EXPECT_NE(scene.out.find("3 frames"), std::string::npos) << scene.out;
}

TEST(Styles, ListsTheOutlineAndItsParameters) {
  auto dir = testing::temp_folder();
  Result r = run("styles", dir);
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("outline"), std::string::npos);
  EXPECT_NE(r.out.find("tension"), std::string::npos);
}

}  // namespace
}  // namespace tsun::e2e

namespace tsun::e2e {
namespace {

TEST(Prepare, RenderUsesTheCacheRebuildsAStaleOneAndDistrustsACorruptOne) {
  auto dir = testing::temp_folder();
  const std::string cache = (dir / "li.tsurf").string();
  const std::string scene = sample_scene();
  Result p =
      run("prepare " + scene + " --cache " + cache + " --stats " + (dir / "p.json").string(), dir);
  ASSERT_EQ(p.status, 0) << p.err;
  ASSERT_TRUE(fs::exists(cache));
  EXPECT_NE(testing::read_bytes(dir / "p.json").find("bytes_per_triangle"), std::string::npos);
  Result info = run("info " + cache, dir);
  EXPECT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("checksum good"), std::string::npos) << info.out;
  const std::string render = "render " + scene +
                             " -f 1 --set render.width=160 --set render.height=90"
                             " --set output.preview= --progress none"
                             " --set 'render.debug_layers=[streamline, ridge]' --cache " +
                             cache;
  Result valid = run(render + " -o " + (dir / "a.exr").string(), dir);
  ASSERT_EQ(valid.status, 0) << valid.err;
  EXPECT_NE(valid.err.find("surface analysis from " + cache), std::string::npos) << valid.err;
  Exr e = read_exr(dir / "a.exr");
  const int streamline = e.channel("streamline.Y"), ridge = e.channel("ridge.Y");
  ASSERT_GE(streamline, 0);
  ASSERT_GE(ridge, 0);
  double drawn = 0;
  for (size_t i = 0; i < size_t(e.spec.width) * e.spec.height; ++i) drawn += e.at(i, streamline);
  EXPECT_GT(drawn, 100);
  // Other analysis parameters: the cache is stale, rebuilt, and the user is told.
  Result stale = run(render + " --set surface.alpha=0.8 -o " + (dir / "b.exr").string(), dir);
  ASSERT_EQ(stale.status, 0) << stale.err;
  EXPECT_NE(stale.err.find("is stale"), std::string::npos) << stale.err;
  // A flipped byte: corrupt, not trusted, rebuilt; the frame is the same as from a good cache.
  std::string bytes = testing::read_bytes(cache);
  bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 1);
  testing::write_text(cache, bytes);
  Result corrupt = run(render + " --set surface.alpha=0.8 -o " + (dir / "c.exr").string(), dir);
  ASSERT_EQ(corrupt.status, 0) << corrupt.err;
  EXPECT_NE(corrupt.err.find("is corrupt"), std::string::npos) << corrupt.err;
  EXPECT_EQ(read_exr(dir / "b.exr").pixels, read_exr(dir / "c.exr").pixels);
}

// `--cache DIR`, a folder that exists, holds the caches under their own names: `tsun prepare`
// writes the surface analysis there (it once tried to rename the file over the folder after the
// whole analysis, and failed), the meshed terrain, paper sheet and shadow map beside it, and a
// render reads all four from there. Its --progress rises to 100%, and so does a first render's
// while it makes the analysis.
TEST(Prepare, CacheGivenAsAFolderKeepsTheFilesInIt) {
  auto dir = testing::temp_folder();
  const fs::path folder = dir / "caches";
  fs::create_directories(folder);
  const std::string size = " --set render.width=160 --set render.height=90";
  auto percents_in = [](const std::string& out) {
    std::vector<int> percents;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);)
      if (int n; std::sscanf(line.c_str(), "%d%% done", &n) == 1) percents.push_back(n);
    return percents;
  };
  Result p = run(
      "prepare " + sample_scene() + size + " --progress percent --cache " + folder.string(), dir);
  ASSERT_EQ(p.status, 0) << p.err;
  const std::vector<int> percents = percents_in(p.out);
  ASSERT_GE(percents.size(), 5u) << p.out;
  EXPECT_TRUE(std::is_sorted(percents.begin(), percents.end())) << p.out;
  EXPECT_EQ(percents.back(), 100) << p.out;
  std::vector<std::string> made;
  for (const auto& f : fs::directory_iterator(folder)) made.push_back(f.path().filename());
  std::sort(made.begin(), made.end());
  ASSERT_EQ(made.size(), 4u);
  EXPECT_EQ(made[0].rfind("paper-", 0), 0u) << made[0];
  EXPECT_EQ(made[1].rfind("shadow-", 0), 0u) << made[1];
  EXPECT_EQ(made[2].rfind("surface-", 0), 0u) << made[2];
  EXPECT_EQ(fs::path(made[2]).extension(), ".tsurf");
  EXPECT_EQ(made[3].rfind("terrain-", 0), 0u) << made[3];
  EXPECT_EQ(fs::path(made[3]).extension(), ".tmesh");
  // A render with the ridge layer, which needs the analysis, from the caches in `cache`.
  auto render = [&](const fs::path& cache, const std::string& exr) {
    return run("render " + sample_scene() + " -f 1" + size +
                   " --set output.preview= --progress percent"
                   " --set 'render.debug_layers=[ridge]' --cache " +
                   cache.string() + " -o " + (dir / exr).string(),
               dir);
  };
  Result r = render(folder, "a.exr");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("surface analysis from " + (folder / made[2]).string()), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("paper sheet from " + folder.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("terrain from " + (folder / made[3]).string()), std::string::npos) << r.err;
  // A first render (an empty cache folder) makes the analysis while its frame waits for it, and
  // the progress moves while it does: between the frame's view (22%) and its strokes (45%).
  const fs::path empty = dir / "empty";
  fs::create_directories(empty);
  Result first = render(empty, "b.exr");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("analysing the surface"), std::string::npos) << first.err;
  const std::vector<int> seen = percents_in(first.out);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end())) << first.out;
  EXPECT_GE(std::count_if(seen.begin(), seen.end(), [](int n) { return n > 22 && n < 45; }), 5)
      << first.out;
}

// No usable cache folder (no $TSUN_CACHE_DIR, no $HOME, and a temporary one open to others):
// the outline needs no surface analysis, so the frame is still rendered, the paper sheet made
// for this process, and the user told why.
TEST(Render, WithoutAUsableCacheFolderThePaperSheetIsMadeAndSaid) {
  auto dir = testing::temp_folder();
  const fs::path tmp = dir / "tmp", open = tmp / ("tsun-cache-" + std::to_string(::geteuid()));
  fs::create_directories(open);
  fs::permissions(open, fs::perms::all);
  const std::string out = (dir / "f.0001.exr").string();
  const std::string cmd = "cd '" + dir.string() + "' && env -u TSUN_CACHE_DIR -u HOME TMPDIR='" +
                          tmp.string() + "' " + TSUN_BINARY + " render " + sample_scene() +
                          " -f 1 --set render.width=160 --set render.height=90"
                          " --set output.preview= --progress none -o " +
                          (dir / "f.####.exr").string() + " 2>" + (dir / "err.txt").string();
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 0) << testing::read_bytes(dir / "err.txt");
  EXPECT_TRUE(fs::exists(out));
  const std::string err = testing::read_bytes(dir / "err.txt");
  EXPECT_NE(err.find("not a private folder"), std::string::npos) << err;
  EXPECT_NE(err.find("made for this process only"), std::string::npos) << err;
}

// `tsun prepare` makes the shot's meshed terrain, paper sheet and shadow map beside the surface
// cache, and a render at that size reads them: the frame is the one a render making its own
// gives, to the bit.
TEST(Prepare, MakesThePaperSheetAndShadowMapThatRendersThenRead) {
  auto dir = testing::temp_folder();
  const std::string cache = (dir / "li.tsurf").string();
  const std::string size = " --set render.width=192 --set render.height=108";
  Result p = run("prepare " + sample_scene() + size + " --cache " + cache, dir);
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_NE(p.err.find("making the paper sheet into " + dir.string()), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("making the shadow map into " + dir.string()), std::string::npos) << p.err;
  auto files_ending = [&](const std::string& extension) {
    std::vector<fs::path> found;
    for (const auto& f : fs::directory_iterator(dir))
      if (f.path().extension() == extension) found.push_back(f.path());
    return found;
  };
  const std::vector<fs::path> sheets = files_ending(".tpaper");
  ASSERT_EQ(sheets.size(), 1u);
  Result info = run("info " + sheets[0].string(), dir);
  EXPECT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("checksum good"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("192 x 108"), std::string::npos) << info.out;
  const std::vector<fs::path> maps = files_ending(".tshadow");
  ASSERT_EQ(maps.size(), 1u);
  Result map_info = run("info " + maps[0].string(), dir);
  EXPECT_EQ(map_info.status, 0) << map_info.err;
  EXPECT_NE(map_info.out.find("checksum good"), std::string::npos) << map_info.out;
  EXPECT_NE(map_info.out.find("light from"), std::string::npos) << map_info.out;
  const std::vector<fs::path> meshes = files_ending(".tmesh");
  ASSERT_EQ(meshes.size(), 1u);
  Result mesh_info = run("info " + meshes[0].string(), dir);
  EXPECT_EQ(mesh_info.status, 0) << mesh_info.err;
  EXPECT_NE(mesh_info.out.find("checksum good"), std::string::npos) << mesh_info.out;
  EXPECT_NE(mesh_info.out.find("837218 triangles"), std::string::npos) << mesh_info.out;
  const std::string render = "render " + sample_scene() + " -f 1" + size +
                             " --set output.preview= --progress none --cache " + cache;
  Result read = run(render + " -o " + (dir / "a.exr").string(), dir);
  ASSERT_EQ(read.status, 0) << read.err;
  EXPECT_NE(read.err.find("paper sheet from " + dir.string()), std::string::npos) << read.err;
  EXPECT_NE(read.err.find("shadow map from " + dir.string()), std::string::npos) << read.err;
  EXPECT_NE(read.err.find("terrain from " + meshes[0].string()), std::string::npos) << read.err;
  setenv("TSUN_SHOT_CACHE_DIR", "none", 1);
  Result made = run(render + " -o " + (dir / "b.exr").string(), dir);
  unsetenv("TSUN_SHOT_CACHE_DIR");
  ASSERT_EQ(made.status, 0) << made.err;
  EXPECT_EQ(made.err.find("paper sheet"), std::string::npos) << made.err;
  EXPECT_EQ(made.err.find("shadow map"), std::string::npos) << made.err;
  EXPECT_EQ(made.err.find("terrain"), std::string::npos) << made.err;
  EXPECT_EQ(read_exr(dir / "a.exr").pixels, read_exr(dir / "b.exr").pixels);
  // A damaged sheet is bad input to `tsun info`, and a render makes its own again.
  testing::flip_bits(sheets[0], std::streamoff(fs::file_size(sheets[0]) / 2), 1);
  expect_refused_command("info " + sheets[0].string(), "not a usable paper cache", dir,
                         (dir / "none").string());
  Result mended = run(render + " -o " + (dir / "c.exr").string(), dir);
  ASSERT_EQ(mended.status, 0) << mended.err;
  EXPECT_NE(mended.err.find("is corrupt"), std::string::npos) << mended.err;
  EXPECT_EQ(read_exr(dir / "c.exr").pixels, read_exr(dir / "b.exr").pixels);
}

}  // namespace
}  // namespace tsun::e2e
