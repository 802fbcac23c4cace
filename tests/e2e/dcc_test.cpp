// Cameras from DCCs, against the real program: Blender (headless) makes a terrain and an
// animated camera, exports them with its own exporters, and projects known points; tsun renders
// the shot and its projection of the same points must land within half a pixel of Blender's on
// every frame. And bad camera files are refused at their line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

// Runs a script of tests/blender in Blender, headless, with `out` as its argument and this
// build's tsun as $TSUN_BINARY (for the add-on), its surface caches in the tests' shared cache,
// not the user's ~/.cache.
void run_blender(const std::string& script, const fs::path& out) {
  const std::string cmd = "TSUN_BINARY=" + std::string(TSUN_BINARY) + " TSUN_CACHE_DIR='" +
                          std::string(TSUN_TEST_CACHE_DIR) + "'" +
                          " blender -b --factory-startup -P " + std::string(TSUN_SOURCE_DIR) +
                          "/tests/blender/" + script + " -- " + out.string() + " > " +
                          (out / "blender.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << testing::read_bytes(out / "blender.log");
  ASSERT_NE(testing::read_bytes(out / "blender.log").find("TSUN_BLENDER_DONE"), std::string::npos)
      << testing::read_bytes(out / "blender.log");
}

// Blender makes the shot with `script`; tsun renders `scene` (its files, in the same folder);
// on every frame tsun's projection (the EXR's worldToScreen) of the known points must land within
// half a pixel of Blender's.
// Returns the folder, for further checks.
fs::path expect_projects_like_blender(const std::string& script, const std::string& scene_text) {
  auto dir = testing::temp_folder();
  run_blender(script, dir);
  if (::testing::Test::HasFatalFailure()) return dir;
  const std::string scene = testing::write_text(dir / "scene.yaml", scene_text);
  Result r = run("render " + scene + " --progress none -o " + (dir / "f.####.exr").string(), dir);
  EXPECT_EQ(r.status, 0) << r.err;
  if (r.status != 0) return dir;
  const auto frames = nlohmann::json::parse(testing::read_bytes(dir / "points.json"));
  EXPECT_EQ(frames.size(), 6u);
  for (const auto& f : frames) {
    const int frame = f["frame"];
    char name[32];
    std::snprintf(name, sizeof name, "f.%04d.exr", frame);
    auto in = OIIO::ImageInput::open((dir / name).string());
    EXPECT_TRUE(in) << name;
    if (!in) return dir;
    const OIIO::ParamValue* m = in->spec().find_attribute("worldToScreen", OIIO::TypeMatrix);
    EXPECT_NE(m, nullptr) << name;
    if (!m) return dir;
    const float* w = static_cast<const float*>(m->data());
    for (const auto& p : f["points"]) {
      const double x = p["tsun"][0], y = p["tsun"][1], z = p["tsun"][2];
      double h[4];
      for (int j = 0; j < 4; ++j) h[j] = x * w[j] + y * w[4 + j] + z * w[8 + j] + w[12 + j];
      const double px = (h[0] / h[3] + 1) / 2 * 320, py = (1 - h[1] / h[3]) / 2 * 180;
      EXPECT_LT(std::hypot(px - double(p["pixel"][0]), py - double(p["pixel"][1])), 0.5)
          << "frame " << frame << ": tsun " << px << ", " << py << " Blender " << p["pixel"];
    }
  }
  return dir;
}

TEST(DccCameras, TheChanCameraProjectsLikeBlenderOnEveryFrame) {
  expect_projects_like_blender("chan_camera_scene.py",
                               "terrain: {source: terrain.obj}\n"
                               "camera: {file: camera.chan}\n"
                               "diffusion: {enabled: false}\n"
                               "render: {width: 320, height: 180, frames: 1-6}\n");
}

TEST(DccCameras, TheGltfCameraAndMeshProjectLikeBlenderOnEveryFrame) {
  const fs::path dir =
      expect_projects_like_blender("gltf_camera_scene.py",
                                   "terrain: {source: shot.glb}\n"
                                   "camera: {file: shot.glb}\n"
                                   "diffusion: {enabled: false}\n"
                                   "render: {width: 320, height: 180, frames: 1-6}\n");
  // The exporter splits vertices at flat-shaded faces; tsun welds them back into one surface:
  // the 41 x 41 grid, with only its 160 outer edges on a border.
  Result info = run("info " + (dir / "shot.glb").string(), dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("1681 vertices, 3200 triangles"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("(160 on borders)"), std::string::npos) << info.out;
}

TEST(DccCameras, BadCameraFilesAreRefused) {
  auto dir = testing::temp_folder();
  const std::string dem =
      std::string(TSUN_SOURCE_DIR) + "/samples/li_river/yangshuo_li_river_648x648_u16_feet.png";
  auto scene = [&](const std::string& name, const std::string& camera) {
    return testing::write_text(dir / name, "terrain: {source: " + dem +
                                               ", cell_size: 90}\ncamera: " + camera +
                                               "\nrender: {width: 64, height: 36, frames: 1-3}\n");
  };
  const std::string out = (dir / "o.####.exr").string();
  testing::write_text(dir / "short.chan",
                      "1 27000 700 20700 -10 0 0 50\n"
                      "2 27010 700 20700 -10 0 0\n"
                      "3 27020 700 20700 -10 0 0 50 7\n");
  expect_refused_command("render " + scene("a.yaml", "{file: short.chan}") + " -o " + out,
                         "short.chan:3:1: line 3 has 9 columns", dir,
                         (dir / "o.0001.exr").string());
  testing::write_text(dir / "word.chan", "1 27000 700 20700 -10 zero 0 50\n");
  expect_refused_command("render " + scene("b.yaml", "{file: word.chan}") + " -o " + out,
                         "word.chan:1:23: 'zero' is not a number", dir,
                         (dir / "o.0001.exr").string());
  testing::write_text(dir / "two.chan",
                      "1 27000 700 20700 -10 0 0 50\n2 27010 700 20700 -10 0 0 50\n");
  expect_refused_command("render " + scene("c.yaml", "{file: two.chan}") + " -f 1-5 -o " + out,
                         "c.yaml:2:16: the camera file " + (dir / "two.chan").string() +
                             " covers frames 1-2; the render asks for frames it does not have: 3-5",
                         dir, (dir / "o.0001.exr").string());
  expect_refused_command("render " +
                             scene("d.yaml",
                                   "{file: two.chan, keys: [{frame: 1, position: [0, 0, 0], "
                                   "look_at: [1, 0, 0]}]}") +
                             " -o " + out,
                         "give camera.keys or camera.file, not both", dir,
                         (dir / "o.0001.exr").string());
  testing::write_text(dir / "empty.gltf",
                      R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})");
  expect_refused_command("render " + scene("e.yaml", "{file: empty.gltf}") + " -o " + out,
                         "empty.gltf: the glTF file has no perspective camera", dir,
                         (dir / "o.0001.exr").string());
  expect_refused_command(
      "render " + scene("f.yaml", "{file: empty.gltf, rotation_order: ZXY}") + " -o " + out,
      "camera.rotation_order is for .chan files", dir, (dir / "o.0001.exr").string());
  testing::write_text(dir / "cam.fbx", "");
  expect_refused_command("render " + scene("g.yaml", "{file: cam.fbx}") + " -o " + out,
                         "camera files are Nuke .chan or glTF", dir, (dir / "o.0001.exr").string());
}

}  // namespace
}  // namespace tsun::e2e

namespace tsun::e2e {
namespace {

TEST(Compositing, TheOiiotoolRecipeRegradesByTheRule) {
  auto dir = testing::temp_folder();
  const fs::path frame = dir / "f.exr", graded = dir / "g.exr", same = dir / "s.exr";
  Result r = run("render " + std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river_tsun.yaml" +
                     " -f 1 --set render.width=160 --set render.height=90 --set output.preview= "
                     "--progress none -o " +
                     frame.string(),
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string recipe = std::string(TSUN_SOURCE_DIR) + "/pipeline/comp/regrade.sh ";
  const std::string log = (dir / "recipe.log").string();
  ASSERT_EQ(std::system((recipe + frame.string() + " " + graded.string() +
                         " hemp_fiber=0.5 boneless=0 axe_cut=2 > " + log + " 2>&1")
                            .c_str()),
            0)
      << testing::read_bytes(log);
  ASSERT_EQ(
      std::system((recipe + frame.string() + " " + same.string() + " > " + log + " 2>&1").c_str()),
      0)
      << testing::read_bytes(log);
  // The rule, computed here from the frame's own layers and header colours.
  Exr in = read_exr(frame), g = read_exr(graded), s = read_exr(same);
  const Recombination rule = recombination_of(in);
  ASSERT_TRUE(rule.found);
  const std::vector<std::pair<std::string, double>> weights{
      {"outline", 1}, {"boneless", 0}, {"hemp_fiber", 0.5}, {"lotus_leaf", 1}, {"axe_cut", 2}};
  double changed = 0;
  for (size_t p = 0; p < size_t(in.spec.width) * in.spec.height; ++p) {
    double sum = 0;
    for (const auto& [layer, w] : weights) sum += w * in.at(p, in.channel(layer + ".Y"));
    for (int c = 0; c < 3; ++c) {
      const char* name = c == 0 ? "R" : c == 1 ? "G" : "B";
      const double want = rule.rgb(c, sum);
      ASSERT_NEAR(g.at(p, g.channel(name)), want, 1e-5) << "pixel " << p << " " << name;
      // All weights 1: the beauty as rendered.
      ASSERT_NEAR(s.at(p, s.channel(name)), in.at(p, in.channel(name)), 1e-5) << "pixel " << p;
      changed += std::abs(want - in.at(p, in.channel(name)));
    }
    ASSERT_NEAR(g.at(p, g.channel("ink.Y")), sum, 1e-5);
  }
  EXPECT_GT(changed, 1.0);  // the weights did change the picture
}

}  // namespace
}  // namespace tsun::e2e

namespace tsun::e2e {
namespace {

TEST(BlenderAddon, RendersAndItsCompositorRegradesEachLayer) {
  auto dir = testing::temp_folder();
  run_blender("addon_test.py", dir);
  if (HasFatalFailure()) return;
  const auto result = nlohmann::json::parse(testing::read_bytes(dir / "addon_result.json"));
  EXPECT_EQ(result["render"][0], "FINISHED");
  EXPECT_EQ(result["animation"][0], "FINISHED");
  EXPECT_EQ(result["anim_files"], nlohmann::json({"anim.0001.exr", "anim.0002.exr"}));
  EXPECT_EQ(result["sequence"], "SEQUENCE");
  // tsun's own message reaches the artist; the operator is cancelled, nothing raised.
  EXPECT_EQ(result["bad_render"][0], "CANCELLED");
  EXPECT_NE(std::string(result["bad_message"]).find("must end in .exr"), std::string::npos)
      << result["bad_message"];
  EXPECT_EQ(std::string(result["bad_message"]).find("Traceback"), std::string::npos);

  Exr frame = read_exr(dir / "frame.0001.exr"), all = read_exr(dir / "comp_all_0001.exr"),
      nohemp = read_exr(dir / "comp_nohemp_0001.exr");
  ASSERT_EQ(all.spec.width, frame.spec.width);
  ASSERT_EQ(all.spec.height, frame.spec.height);
  const Recombination rule = recombination_of(frame);
  ASSERT_TRUE(rule.found);
  const int hemp = frame.channel("hemp_fiber.Y"), total = frame.channel("ink.Y");
  ASSERT_GE(hemp, 0);
  double worst_all = 0, worst_nohemp = 0, hemp_ink = 0;
  for (size_t p = 0; p < size_t(frame.spec.width) * frame.spec.height; ++p) {
    const double without_hemp = double(frame.at(p, total)) - frame.at(p, hemp);
    hemp_ink += frame.at(p, hemp);
    for (int c = 0; c < 3; ++c) {
      const char* name = c == 0 ? "R" : c == 1 ? "G" : "B";
      worst_all = std::max(worst_all, std::abs(double(all.at(p, all.channel(name))) -
                                               frame.at(p, frame.channel(name))));
      const double want = rule.rgb(c, without_hemp);
      worst_nohemp = std::max(worst_nohemp, std::abs(nohemp.at(p, nohemp.channel(name)) - want));
    }
  }
  EXPECT_GT(hemp_ink, 1.0);  // hemp-fiber laid ink, so weight 0 had something to remove
  EXPECT_LT(worst_all, 1e-3) << "all weights 1: the compositor's result against tsun's beauty";
  EXPECT_LT(worst_nohemp, 1e-3) << "hemp_fiber at 0: against the rule without that layer";
}

}  // namespace
}  // namespace tsun::e2e
