// `tsun stroke`, the brush playground: the shipped strokes files, its layers, its bad input;
// and the scene's brush settings reaching the render.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;
using testing::write_text;

std::string strokes_sample(const std::string& name) {
  return std::string(TSUN_SOURCE_DIR) + "/samples/strokes/" + name;
}

TEST(Stroke, ShippedStrokesFilesPaintWithTheirLayers) {
  auto dir = testing::temp_folder();
  Result r =
      run("stroke " + strokes_sample("fig5_10_slanted.yaml") + " -o " + (dir / "f.exr").string() +
              " --preview " + (dir / "f.png").string() + " --stats " + (dir / "f.json").string(),
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "f.png"));
  EXPECT_NE(testing::read_bytes(dir / "f.json").find("bristle_deposits"), std::string::npos);
  Exr e = read_exr(dir / "f.exr");
  const int ink = e.channel("ink.Y"), r1 = e.channel("r1.Y"), r2 = e.channel("r2.Y");
  ASSERT_GE(ink, 0);
  ASSERT_GE(r1, 0);
  ASSERT_GE(r2, 0);
  EXPECT_GE(e.channel("water.Y"), 0);
  EXPECT_FALSE(e.spec.find_attribute("worldtocamera"));  // no camera on a sheet of paper
  double row1 = 0, row2 = 0;
  const size_t n = size_t(e.spec.width) * e.spec.height;
  for (size_t p = 0; p < n; ++p) {
    ASSERT_NEAR(e.at(p, ink), e.at(p, r1) + e.at(p, r2), 1e-6);
    row1 += e.at(p, r1), row2 += e.at(p, r2);
  }
  EXPECT_GT(row1, 0);
  EXPECT_GT(row2, 0);

  // Fig 5.6: two contours of vertical strokes, the right one pressed harder at its turning
  // points (0.8 against 0.6), so it swells wider (eq. 5.6); the sheet between is bare paper.
  r = run("stroke " + strokes_sample("fig5_6_vertical.yaml") + " -o " + (dir / "v.exr").string(),
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  {
    Exr v = read_exr(dir / "v.exr");
    const int c = v.channel("strokes.Y");
    ASSERT_GE(c, 0);
    const int W = v.spec.width, H = v.spec.height;
    size_t left = 0, right = 0, bare = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const float k = v.at(size_t(y) * W + x, c);
        if (k > 0.05f) (x < W / 2 ? left : right) += 1;
        bare += k < 0.01f;
      }
    EXPECT_GT(left, 2000u) << "the left contour is missing";
    EXPECT_GT(double(right), 1.05 * double(left)) << "pressure 0.8 should swell wider than 0.6";
    EXPECT_GT(double(bare), 0.8 * W * H) << "most of the sheet is bare paper";
  }
  // Fig 4.7: a dense stroke laid into a still-wet dilute one runs out into it (left); laid after
  // it dried, it stays where it was put (right): the dense ink covers more on the left.
  r = run("stroke " + strokes_sample("fig4_7_wet_in_wet.yaml") + " -o " + (dir / "w.exr").string(),
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  {
    Exr w = read_exr(dir / "w.exr");
    const int dilute = w.channel("dilute.Y"), dense = w.channel("dense.Y");
    ASSERT_GE(dilute, 0);
    ASSERT_GE(dense, 0);
    const int W = w.spec.width, H = w.spec.height;
    size_t dense_left = 0, dense_right = 0, dilute_left = 0, dilute_right = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const size_t p = size_t(y) * W + x;
        if (w.at(p, dense) > 0.02f) (x < W / 2 ? dense_left : dense_right) += 1;
        if (w.at(p, dilute) > 0.02f) (x < W / 2 ? dilute_left : dilute_right) += 1;
      }
    EXPECT_GT(dilute_left, 5000u);
    EXPECT_GT(dilute_right, 5000u);
    EXPECT_GT(dense_right, 500u) << "the dry-on-dry dense stroke is missing";
    EXPECT_GT(double(dense_left), 1.4 * double(dense_right))
        << "wet in wet should feather the dense ink out into the dilute stroke";
  }
  // Flying white: the drier the brush, the more of a stroke it leaves bare; a stroke lifted at
  // along 0.6 keeps more of its ink at its end than one run to along 1.
  r = run("stroke " + strokes_sample("flying_white.yaml") + " -o " + (dir / "fw.exr").string(),
          dir);
  ASSERT_EQ(r.status, 0) << r.err;
  {
    Exr w = read_exr(dir / "fw.exr");
    const int c = w.channel("strokes.Y");
    ASSERT_GE(c, 0);
    auto band = [&](int x0, int x1, int y0, int y1) {
      double sum = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) sum += w.at(size_t(y) * w.spec.width + x, c);
      return sum;
    };
    const double dry20 = band(0, 600, 20, 100), dry45 = band(0, 600, 100, 180),
                 dry80 = band(0, 600, 180, 260);
    EXPECT_GT(dry20, 1.05 * dry45);
    EXPECT_GT(dry45, 1.05 * dry80);
    const double wet100 = band(600, 1200, 20, 100), wet190 = band(600, 1200, 180, 260);
    EXPECT_GT(wet190, 1.2 * wet100);
    EXPECT_GT(band(800, 1200, 420, 500), 1.2 * band(800, 1200, 300, 380));
  }
}

TEST(Stroke, BadStrokesFilesAreRefusedAtTheirLineAndColumn) {
  auto dir = testing::temp_folder();
  const std::string out = (dir / "out.exr").string();
  auto refused = [&](const std::string& name, const std::string& text, const std::string& what) {
    write_text(dir / name, text);
    expect_refused_command("stroke " + (dir / name).string() + " -o " + out, what, dir, out);
  };
  refused("one_point.yaml", "strokes:\n  - points: [[1, 2]]\n", "one_point.yaml:2:13:");
  refused("negative.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    b: -3\n",
          "negative.yaml:3:8:");
  refused("pressure.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    pressure: [1, 1.5]\n",
          "pressure.yaml:3:19:");
  refused("along.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    along: [0, -1]\n",
          "along.yaml:3:16:");
  refused("key.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    presure: 1\n",
          "key.yaml:3:5: unknown key 'strokes[0].presure'");
  refused("brush_key.yaml", "brush: {wetnes: 3}\nstrokes: []\n", "brush_key.yaml:1:9:");
  refused("preset.yaml", "brush: {preset: badger}\nstrokes: []\n", "no brush preset 'badger'");
  refused("layer.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    layer: sky\n",
          "layer.yaml:3:12: no layer 'sky'");
  refused("technique.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    technique: flat\n",
          "technique.yaml:3:16:");
  refused("counts.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n    a: [1, 2, 3]\n",
          "counts.yaml:3:8:");
  refused("syntax.yaml", "strokes: [\n", "syntax.yaml:2:");
  // Command line: the output must be an EXR in a folder that exists.
  write_text(dir / "good.yaml", "strokes:\n  - points: [[1, 2], [30, 4]]\n");
  expect_refused_command(
      "stroke " + (dir / "good.yaml").string() + " -o " + (dir / "a.png").string(),
      "must end in .exr", dir, (dir / "a.png").string());
  expect_refused_command(
      "stroke " + (dir / "good.yaml").string() + " -o " + (dir / "no" / "a.exr").string(),
      "does not exist", dir, (dir / "no" / "a.exr").string());
}

TEST(Stroke, ScenesChooseTheBrushAndEachStyleCanOverrideIt) {
  auto dir = testing::temp_folder();
  const std::string small =
      " -f 1 --set render.width=160 --set render.height=90"
      " --set output.preview= --progress none";
  auto render = [&](const std::string& sets, const std::string& name) {
    Result r = run("render " + sample_scene() + small + sets + " -o " + (dir / name).string(), dir);
    EXPECT_EQ(r.status, 0) << r.err;
    return read_exr(dir / name);
  };
  // The sample's outline carries a brush of its own; these renders replace it with one that
  // does not, so the scene-wide brush reaches it.
  const std::string plain = " --set 'styles=[{style: outline}]'";
  Exr mixed = render(plain, "mixed.exr");
  Exr sheep = render(plain + " --set brush.preset=sheep", "sheep.exr");
  Exr styled = render(" --set 'styles=[{style: outline, brush: {preset: sheep}}]'", "styled.exr");
  EXPECT_NE(mixed.spec.get_string_attribute("tsun:sceneHash"),
            sheep.spec.get_string_attribute("tsun:sceneHash"));
  EXPECT_NE(mixed.pixels, sheep.pixels);
  EXPECT_EQ(sheep.pixels, styled.pixels);  // the same brush, reached two ways
  expect_refused_command(
      "render " + sample_scene() + small + " --set brush.wetnes=3 -o " + (dir / "bad.exr").string(),
      "--set brush.wetnes=3", dir, (dir / "bad.exr").string());
  expect_refused_command("render " + sample_scene() + small + " --set brush.preset=badger -o " +
                             (dir / "bad.exr").string(),
                         "no brush preset 'badger'", dir, (dir / "bad.exr").string());
}

}  // namespace
}  // namespace tsun::e2e

namespace tsun::e2e {
namespace {

TEST(Drop, WritesTheBlotAndItsFigures) {
  auto dir = testing::temp_folder();
  Result r = run("drop --paper silk --steps 40 -o " + (dir / "d.exr").string() + " --preview " +
                     (dir / "d.png").string() + " --stats " + (dir / "d.json").string(),
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "d.png"));
  const std::string stats = testing::read_bytes(dir / "d.json");
  for (const char* key : {"spread_radius", "carbon_in", "carbon_out", "\"steps\": 40"})
    EXPECT_NE(stats.find(key), std::string::npos) << key << " in " << stats;
  Exr e = read_exr(dir / "d.exr");
  EXPECT_GE(e.channel("drop.Y"), 0);
  EXPECT_GE(e.channel("water.Y"), 0);
}

TEST(Drop, BadInputIsRefused) {
  auto dir = testing::temp_folder();
  const std::string out = (dir / "d.exr").string();
  expect_refused_command("drop --paper blotting -o " + out, "(shipped: hsuan, silk, sized", dir,
                         out);
  expect_refused_command("drop --set paper.absorbency_base=2 -o " + out,
                         "--set paper.absorbency_base=2", dir, out);
  expect_refused_command("drop --steps -3 -o " + out, "--steps", dir, out);
  expect_refused_command("drop --set paper.wetness=1 -o " + out, "no parameter 'wetness'", dir,
                         out);
  expect_refused_command("drop --ink lumpy -o " + out, "fine or coarse", dir, out);
}

TEST(Render, DiffusionRunsOnEveryFrameConservesCarbonAndCanBeTurnedOff) {
  auto dir = testing::temp_folder();
  const std::string small =
      " -f 1 --set render.width=320 --set render.height=180"
      " --set output.preview= --progress none";
  Result on = run("render " + sample_scene() + small + " -o " + (dir / "on.exr").string() +
                      " --stats " + (dir / "on.json").string(),
                  dir);
  Result off = run("render " + sample_scene() + small + " --set diffusion.enabled=false -o " +
                       (dir / "off.exr").string(),
                   dir);
  ASSERT_EQ(on.status, 0) << on.err;
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_NE(read_exr(dir / "on.exr").pixels, read_exr(dir / "off.exr").pixels);
  const auto stats = nlohmann::json::parse(testing::read_bytes(dir / "on.json"));
  const auto& d = stats["frames"][0]["diffusion"];
  EXPECT_GT(d["steps"].get<int>(), 0);
  const double in = d["carbon_in"], out = d["carbon_out"];
  EXPECT_GT(in, 0);
  EXPECT_LT(std::abs(out - in) / in, 1e-4);
}

}  // namespace
}  // namespace tsun::e2e
