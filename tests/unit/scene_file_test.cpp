#include <gtest/gtest.h>

#include "test_files.h"
#include "tsun/core/error.h"
#include "tsun/scene/scene.h"
#include "tsun/style/registry.h"
#include "tsun/terrain/registry.h"

namespace tsun {
namespace {

using testing::temp_folder;
using testing::write_text;

Scene load(const std::string& path, const std::vector<Override>& o = {}) {
  return load_scene(path, o, builtin_styles(), builtin_terrain_readers());
}

// The error message of loading `text` as a scene, or "" if it loads.
std::string error_of(const std::string& text, const std::vector<Override>& o = {}) {
  auto dir = temp_folder();
  auto path = write_text(dir / "s.yaml", text);
  try {
    load(path, o);
  } catch (const InputError& e) {
    std::string m = e.what();
    return m.substr(m.find("s.yaml") == std::string::npos ? 0 : m.find("s.yaml"));
  }
  return "";
}

TEST(SceneFile, ReadsTheFixedKeys) {
  auto dir = temp_folder();
  auto path = write_text(dir / "shot.yaml", R"(
terrain:
  source: dem.png
  cell_size: 90
  height_scale: 0.3048
  subdivision: {level: 1, scheme: catmark}
camera:
  keys:
    - {frame: 1, position: [0, 100, 0], look_at: [10, 0, 10], fov: 35}
render: {width: 320, height: 200, frames: "1-5x2"}
styles:
  - {style: outline, width: 4}
paper: {preset: silk}
output: {path: out/x.####.exr}
seed: 7
)");
  Scene s = load(path);
  EXPECT_EQ(s.terrain.source, (dir / "dem.png").string());  // relative to the scene file
  EXPECT_EQ(*s.terrain.cell_size, 90);
  EXPECT_EQ(s.terrain.subdivision_level, 1);
  EXPECT_EQ(s.terrain.subdivision_scheme, SubdivisionScheme::Catmark);
  ASSERT_EQ(s.camera.keys.size(), 1u);
  EXPECT_EQ(s.camera.keys[0].fov, 35);
  EXPECT_EQ(s.render.frames, (std::vector<int>{1, 3, 5}));
  ASSERT_EQ(s.styles.size(), 1u);
  EXPECT_EQ(s.styles[0].params.real("width"), 4);
  EXPECT_EQ(s.styles[0].params.real("taper"), 0.15);  // default filled in
  EXPECT_EQ(s.seed, 7u);
}

TEST(SceneFile, ErrorsNameLineAndColumn) {
  const char* base = "terrain:\n  source: dem.png\n";
  // An unknown key, at its own line and column.
  EXPECT_EQ(error_of(std::string(base) + "  cell_sise: 3\n")
                .rfind("s.yaml:3:3: unknown key 'terrain.cell_sise'", 0),
            0u)
      << error_of(std::string(base) + "  cell_sise: 3\n");
  EXPECT_EQ(error_of(std::string(base) + "rendr: {}\n").rfind("s.yaml:3:1: unknown key 'rendr'", 0),
            0u);
  // A wrong type, at the value.
  std::string wrong = error_of(std::string(base) + "render:\n  width: wide\n");
  EXPECT_EQ(wrong.rfind("s.yaml:4:10: render.width must be an integer", 0), 0u) << wrong;
  // Out of range.
  std::string zero = error_of(std::string(base) + "render: {width: 0}\n");
  EXPECT_EQ(zero.rfind("s.yaml:3:17: render.width = 0 is out of range", 0), 0u) << zero;
  // Too large to allocate.
  EXPECT_NE(
      error_of(std::string(base) + "render: {width: 60000, height: 60000}\n").find("max_memory_mb"),
      std::string::npos);
  // Reversed frames.
  EXPECT_NE(error_of(std::string(base) + "render: {frames: 24-1}\n").find("s.yaml:3:18"),
            std::string::npos);
  // A style parameter that does not exist, and a style that does not exist.
  EXPECT_NE(error_of(std::string(base) + "styles:\n  - {style: outline, widht: 2}\n")
                .find("s.yaml:4:22: style 'outline' has no parameter 'widht'"),
            std::string::npos)
      << error_of(std::string(base) + "styles:\n  - {style: outline, widht: 2}\n");
  EXPECT_NE(
      error_of(std::string(base) + "styles:\n  - {style: crayon}\n").find("unknown style 'crayon'"),
      std::string::npos);
  // Broken YAML.
  EXPECT_EQ(error_of("terrain: [\n").rfind("s.yaml:2:1:", 0), 0u) << error_of("terrain: [\n");
  EXPECT_NE(error_of("render: {}\n").find("no terrain"), std::string::npos);
}

TEST(SceneFile, OverridesApplyAndTheirErrorsNameTheSet) {
  auto dir = temp_folder();
  auto path =
      write_text(dir / "s.yaml", "terrain: {source: dem.png}\nstyles:\n  - {style: outline}\n");
  Scene s = load(path, {parse_override("render.width=960"), parse_override("styles.0.width=7"),
                        parse_override("fog.enabled=false")});
  EXPECT_EQ(s.render.width, 960);
  EXPECT_EQ(s.styles[0].params.real("width"), 7);
  EXPECT_FALSE(s.fog.enabled);
  try {
    load(path, {parse_override("render.width=abc")});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("--set render.width=abc: render.width must be an integer", 0),
        0u)
        << e.what();
  }
  EXPECT_THROW(load(path, {parse_override("render.wdth=3")}), InputError);
  EXPECT_THROW(parse_override("novalue"), InputError);
}

TEST(SceneFile, ZipTakesALevelAndTheDefaultIsTheFastest) {
  const std::string base = "terrain: {source: dem.png}\nstyles:\n  - {style: outline}\n";
  auto dir = temp_folder();
  EXPECT_EQ(load(write_text(dir / "a.yaml", base)).output.compression, "zip:1");
  EXPECT_EQ(
      load(write_text(dir / "b.yaml", base + "output: {compression: zips:6}\n")).output.compression,
      "zips:6");
  EXPECT_EQ(
      load(write_text(dir / "c.yaml", base + "output: {compression: piz}\n")).output.compression,
      "piz");
  EXPECT_EQ(error_of(base + "output: {compression: zip:0}\n"),
            "s.yaml:4:23: output.compression = 'zip:0': only zip and zips take a level, and it is "
            "1 to 9 (zip:1 is the fastest)");
  EXPECT_EQ(error_of(base + "output: {compression: piz:3}\n").substr(0, 12), "s.yaml:4:23:");
  EXPECT_NE(error_of(base + "output: {compression: lzma}\n").find("is not one of: none, rle"),
            std::string::npos);
  // A level keeps a lossless compression lossless for the Cryptomatte ids.
  EXPECT_EQ(error_of(base + "output: {compression: zip:9, cryptomatte: [stroke]}\n"), "");
}

TEST(SceneFile, RenderScaleGivesAProxyOfTheScenesSize) {
  const std::string base = "terrain: {source: dem.png}\nstyles:\n  - {style: outline}\n";
  auto dir = temp_folder();
  const Scene full =
      load(write_text(dir / "a.yaml", base + "render: {width: 1920, height: 1080}\n"));
  EXPECT_EQ(full.render.width, 1920);
  EXPECT_EQ(full.render.scale, 1);
  const Scene half =
      load(write_text(dir / "b.yaml", base + "render: {width: 1920, height: 1080}\n"),
           {parse_override("render.scale=0.5")});
  EXPECT_EQ(half.render.width, 960);
  EXPECT_EQ(half.render.height, 540);
  EXPECT_EQ(half.render.scale, 0.5);
  // Rounded to the nearest pixel, never below one.
  const Scene tiny =
      load(write_text(dir / "c.yaml", base + "render: {width: 33, height: 3, scale: 0.1}\n"));
  EXPECT_EQ(tiny.render.width, 3);
  EXPECT_EQ(tiny.render.height, 1);
  EXPECT_EQ(error_of(base + "render: {scale: 0}\n"),
            "s.yaml:4:17: render.scale = 0 is out of range [0.01, 8]");
  // The memory limit is for the frame as rendered.
  EXPECT_NE(error_of(base + "render: {width: 4000, height: 4000, scale: 4, max_memory_mb: 10000}\n")
                .find("16000x16000 needs about"),
            std::string::npos);
}

TEST(SceneFile, ABareTerrainFileIsAScene) {
  auto dir = temp_folder();
  auto dem = testing::write_image(dir / "dem.png", 4, 4, OIIO::TypeDesc::UINT16,
                                  std::vector<float>(16, 3));
  Scene s = load(dem, {parse_override("terrain.cell_size=90")});
  EXPECT_EQ(s.terrain.source, dem);
  EXPECT_EQ(*s.terrain.cell_size, 90);
  EXPECT_TRUE(s.camera.keys.empty());  // the default framing camera
  ASSERT_EQ(s.styles.size(), 1u);
  EXPECT_EQ(s.styles[0].style, "outline");
}

TEST(SceneFile, MissingFileIsAnInputError) {
  EXPECT_THROW(load("/nonexistent/scene.yaml"), InputError);
}

}  // namespace
}  // namespace tsun
