// The ts'un styles on the sample: each style's layer, layers summing to ink.Y, determinism,
// frame coherence; plugins loaded from the path and bad plugins refused.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

const std::string kSmall =
    " -f 1 --set render.width=320 --set render.height=180 --set output.preview= --progress none";

TEST(Styles, AllSixPaintTheirOwnLayersAndTheLayersAddUp) {
  auto dir = testing::temp_folder();
  const std::string styles =
      " --set 'styles=[{style: outline}, {style: hemp_fiber}, {style: lotus_leaf}, "
      "{style: axe_cut}, {style: raindrop}, {style: mi_dot}, {style: boneless}]'";
  Result r = run("render " + sample_scene() + kSmall + styles + " -o " + (dir / "f.exr").string() +
                     " --stats " + (dir / "f.json").string(),
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  Exr e = read_exr(dir / "f.exr");
  const std::vector<std::string> layers{"outline",  "hemp_fiber", "lotus_leaf", "axe_cut",
                                        "raindrop", "mi_dot",     "boneless"};
  const int ink = e.channel("ink.Y");
  ASSERT_GE(ink, 0);
  std::vector<int> c;
  for (const auto& l : layers) {
    c.push_back(e.channel(l + ".Y"));
    ASSERT_GE(c.back(), 0) << l;
  }
  std::vector<double> total(layers.size(), 0);
  const size_t n = size_t(e.spec.width) * e.spec.height;
  for (size_t p = 0; p < n; ++p) {
    double sum = 0;
    for (size_t l = 0; l < layers.size(); ++l) sum += e.at(p, c[l]), total[l] += e.at(p, c[l]);
    ASSERT_NEAR(e.at(p, ink), sum, 1e-5);
  }
  for (size_t l = 0; l < layers.size(); ++l) EXPECT_GT(total[l], 0) << layers[l] << " laid no ink";
  const auto stats = nlohmann::json::parse(testing::read_bytes(dir / "f.json"));
  for (const auto& l : layers) EXPECT_GT(stats["frames"][0]["strokes"][l].get<int>(), 0) << l;
}

TEST(Styles, DarkerRockGetsMoreInkPerArea) {
  // Thesis 6.2 and 7.1: dense, dark strokes where the rock is dark, sparse where it is lit. Each
  // texture style on its own (no wash, no diffusion, so the layer is the brush's ink), as the
  // sample lights it and with a dimmer sun: mean density over the terrain pixels.
  auto dir = testing::temp_folder();
  struct Mean {
    double all = 0, dark = 0, lit = 0;  // over all terrain pixels, luminance < 0.5, > 0.7
  };
  auto render = [&](const std::string& style, const std::string& light) {
    const fs::path out = dir / (style + (light.empty() ? "" : "_dim") + ".exr");
    Result r = run("render " + sample_scene() + kSmall + " --set diffusion.enabled=false" +
                       " --set 'styles=[{style: " + style + "}]'" + light + " -o " + out.string(),
                   dir);
    EXPECT_EQ(r.status, 0) << r.err;
    Exr e = read_exr(out);
    const int layer = e.channel(style + ".Y"), lum = e.channel("luminance.Y"),
              depth = e.channel("depth.Z");
    EXPECT_GE(layer, 0);
    EXPECT_GE(lum, 0);
    EXPECT_GE(depth, 0);
    Mean m;
    size_t n = 0, n_dark = 0, n_lit = 0;
    for (size_t p = 0; p < size_t(e.spec.width) * e.spec.height; ++p) {
      if (layer < 0 || lum < 0 || depth < 0 || !std::isfinite(e.at(p, depth))) continue;
      const float l = e.at(p, lum), ink = e.at(p, layer);
      m.all += ink, ++n;
      if (l < 0.5f) m.dark += ink, ++n_dark;
      if (l > 0.7f) m.lit += ink, ++n_lit;
    }
    EXPECT_GT(n_dark, 100u);
    EXPECT_GT(n_lit, 100u);
    m.all /= std::max<size_t>(n, 1), m.dark /= std::max<size_t>(n_dark, 1);
    m.lit /= std::max<size_t>(n_lit, 1);
    return m;
  };
  for (const std::string style : {"hemp_fiber", "lotus_leaf", "axe_cut", "raindrop", "mi_dot"}) {
    const Mean as_lit = render(style, "");
    const Mean dimmed = render(style, " --set light.intensity=0.35 --set light.ambient=0.1");
    // The same rock, darker: more ink.
    EXPECT_GT(dimmed.all, 1.3 * as_lit.all) << style;
    // In one frame, the dark rock against the lit (its fogged distance included). Mi-dot is
    // left out: it paints the ridges, and on this view they are the lit crests.
    if (style != "mi_dot") EXPECT_GT(as_lit.dark, 1.5 * as_lit.lit) << style;
  }
}

TEST(Styles, SamePixelsForOneAndTwoThreads) {
  auto dir = testing::temp_folder();
  const std::string styles = " --set 'styles=[{style: hemp_fiber}, {style: raindrop}]'";
  for (int t : {1, 2}) {
    Result r =
        run("render " + sample_scene() + kSmall + styles + " --threads " + std::to_string(t) +
                " -o " + (dir / ("t" + std::to_string(t) + ".exr")).string(),
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(read_exr(dir / "t1.exr").pixels, read_exr(dir / "t2.exr").pixels);
}

TEST(Styles, PluginsLoadFromThePathAndBadOnesAreRefused) {
  auto dir = testing::temp_folder();
  const std::string plugins = std::string(TSUN_BUILD_DIR) + "/plugins";
  Result listed = run("styles ox_hair --plugin-path " + plugins, dir);
  EXPECT_EQ(listed.status, 0) << listed.err;
  EXPECT_NE(listed.out.find("ox_hair"), std::string::npos);
  Result without = run("styles ox_hair", dir);
  EXPECT_EQ(without.status, 2);
  const std::string out = (dir / "o.exr").string();
  Result r = run("render " + sample_scene() + kSmall + " --set 'styles=[{style: ox_hair}]'" +
                     " --plugin-path " + plugins + " -o " + out,
                 dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_GE(read_exr(out).channel("ox_hair.Y"), 0);
  // A bad plugin is skipped with a warning naming it; the command goes on with the others.
  // bad_abi aborts if it is ever loaded: its fingerprint must stop it first.
  for (const char* bad : {"bad_abi", "no_entry", "dup_style"}) {
    const std::string folder = std::string(TSUN_BUILD_DIR) + "/test_plugins/" + bad;
    Result skipped = run("styles --plugin-path " + folder + " --plugin-path " + plugins, dir);
    EXPECT_EQ(skipped.status, 0) << bad << ": " << skipped.err;
    EXPECT_NE(skipped.err.find(std::string("tsun: warning: ") + folder + "/" + bad +
                               ".so: plugin skipped"),
              std::string::npos)
        << skipped.err;
    EXPECT_NE(skipped.out.find("ox_hair"), std::string::npos) << bad;
    EXPECT_NE(skipped.out.find("outline  (layer outline.Y)"), std::string::npos) << bad;
  }
  Result abi =
      run("styles --plugin-path " + std::string(TSUN_BUILD_DIR) + "/test_plugins/bad_abi", dir);
  EXPECT_NE(abi.err.find("ABI"), std::string::npos) << abi.err;
  Result dup =
      run("styles --plugin-path " + std::string(TSUN_BUILD_DIR) + "/test_plugins/dup_style", dir);
  EXPECT_NE(dup.err.find("registered twice"), std::string::npos) << dup.err;
  EXPECT_EQ(dup.out.find("outline_again"), std::string::npos) << dup.out;
  // A plugin in a folder every user may write to is not loaded.
  const fs::path open_folder = dir / "open";
  fs::create_directories(open_folder);
  fs::copy_file(plugins + "/ox_hair.so", open_folder / "ox_hair.so");
  fs::permissions(open_folder, fs::perms::all);
  Result open = run("styles ox_hair --plugin-path " + open_folder.string(), dir);
  EXPECT_EQ(open.status, 2) << open.err;
  EXPECT_NE(open.err.find("writable by every user"), std::string::npos) << open.err;
  fs::permissions(open_folder, fs::perms::others_write, fs::perm_options::remove);
  fs::permissions(open_folder / "ox_hair.so", fs::perms::others_write, fs::perm_options::add);
  open = run("styles ox_hair --plugin-path " + open_folder.string(), dir);
  EXPECT_EQ(open.status, 2) << open.err;
  EXPECT_NE(open.err.find("ox_hair.so is writable by every user"), std::string::npos) << open.err;
  expect_refused_command(
      "render " + sample_scene() + kSmall + " --set 'styles=[{style: hemp}]' -o " + out + "x",
      "(registered: axe_cut, boneless, hemp_fiber", dir, out + "x");
}

TEST(Styles, BadStyleParametersAreNamedAtTheirPlace) {
  auto dir = testing::temp_folder();
  const std::string dem =
      std::string(TSUN_SOURCE_DIR) + "/samples/li_river/yangshuo_li_river_648x648_u16_feet.png";
  const std::string head = "terrain: {source: " + dem + ", cell_size: 90}\nstyles:\n";
  const std::string out = (dir / "o.exr").string();
  auto scene = [&](const std::string& name, const std::string& styles) {
    return testing::write_text(dir / name, head + styles);
  };
  // Out of range, unknown, wrong type: the file, line and column of the value or key.
  expect_refused_command(
      "render " + scene("range.yaml", "  - {style: hemp_fiber, lod_spacing: 0}\n") + " -o " + out,
      "range.yaml:3:38: styles.0.lod_spacing = 0 is out of range", dir, out);
  expect_refused_command(
      "render " + scene("key.yaml", "  - style: mi_dot\n    dot_spacng: 3\n") + " -o " + out,
      "key.yaml:4:5: style 'mi_dot' has no parameter 'dot_spacng'", dir, out);
  expect_refused_command(
      "render " + scene("type.yaml", "  - {style: lotus_leaf, reach: far}\n") + " -o " + out,
      "type.yaml:3:32: styles.0.reach must be a number", dir, out);
  // An unknown style: the message lists the ones there are.
  expect_refused_command(
      "render " + scene("style.yaml", "  - {style: hemp}\n") + " -o " + out,
      "style.yaml:3:13: unknown style 'hemp' (registered: axe_cut, boneless, hemp_fiber", dir, out);
}

TEST(Styles, NeighbouringFramesPaintAboutAsManyStrokes) {
  auto dir = testing::temp_folder();
  // Two consecutive frames of the sample's camera move; the stats do not hold ids, so the
  // test reads them from `tsun render --stats`... through the strokes count and a debug run.
  const std::string styles = " --set 'styles=[{style: hemp_fiber}]'";
  Result r = run("render " + sample_scene() +
                     " -f 10-11 --set render.width=320 --set render.height=180"
                     " --set output.preview= --progress none" +
                     styles + " -o " + (dir / "c.####.exr").string() + " --stats " +
                     (dir / "c.json").string(),
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto stats = nlohmann::json::parse(testing::read_bytes(dir / "c.json"));
  const double a = stats["frames"][0]["strokes"]["hemp_fiber"],
               b = stats["frames"][1]["strokes"]["hemp_fiber"];
  EXPECT_GT(a, 0);
  // Neighbouring frames: as the camera comes closer the level of detail adds a few strokes and
  // hardly any go (the ids themselves are checked in tests/unit/styles_test.cpp).
  EXPECT_GE(b, 0.9 * a);
  EXPECT_LE(b, 1.3 * a);
}

TEST(Styles, TheDocsReferenceIsTheGeneratedOne) {
  expect_generated_section("docs/styles.md", "styles", "styles --markdown", testing::temp_folder());
}

}  // namespace
}  // namespace tsun::e2e
