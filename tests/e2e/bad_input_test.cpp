// Every bad input: exit status 2, one error line naming the file, nothing written.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

using testing::read_bytes;
using testing::write_text;

// A small 16-bit height map with some relief.
void write_heightmap(const fs::path& p, int w, int h) {
  std::vector<float> v(size_t(w) * h);
  for (size_t i = 0; i < v.size(); ++i) v[i] = float((i * 37) % 500);
  testing::write_image(p, w, h, OIIO::TypeDesc::UINT16, v);
}

// Runs `tsun render ARGS -o DIR/out.exr` and checks the bad-input contract.
void expect_refused(const std::string& args, const std::string& must_mention, const fs::path& dir,
                    const std::string& output = "") {
  std::string out = output.empty() ? (dir / "out.exr").string() : output;
  expect_refused_command("render " + args + " -o " + out + " --progress none", must_mention, dir,
                         out);
}

TEST(BadInput, MissingFile) {
  auto dir = testing::temp_folder();
  expect_refused((dir / "nothing.yaml").string(), "nothing.yaml", dir);
  write_text(dir / "s.yaml", "terrain: {source: gone.png}\n");
  expect_refused((dir / "s.yaml").string(), "gone.png", dir);
}

TEST(BadInput, TruncatedOrCorruptImages) {
  auto dir = testing::temp_folder();
  write_heightmap(dir / "good.png", 64, 64);
  std::string png = read_bytes(dir / "good.png");
  write_text(dir / "cut.png", png.substr(0, png.size() / 2));
  expect_refused((dir / "cut.png").string(), "cut.png", dir);
  write_heightmap(dir / "good.tif", 64, 64);
  std::string tif = read_bytes(dir / "good.tif");
  write_text(dir / "cut.tif", tif.substr(0, tif.size() / 3));
  expect_refused((dir / "cut.tif").string(), "cut.tif", dir);
  write_text(dir / "junk.exr", "not an exr, not at all");
  expect_refused((dir / "junk.exr").string(), "junk.exr", dir);
  write_heightmap(dir / "good.exr", 64, 64);
  std::string exr = read_bytes(dir / "good.exr");
  write_text(dir / "cut.exr", exr.substr(0, exr.size() / 2));
  expect_refused((dir / "cut.exr").string(), "cut.exr", dir);
}

TEST(BadInput, BadMeshesAndGrids) {
  auto dir = testing::temp_folder();
  write_text(dir / "nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 1\nf 1 2 3\n");
  expect_refused((dir / "nan.obj").string(), "nan.obj:3:5", dir);
  write_text(dir / "nofaces.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\n");
  expect_refused((dir / "nofaces.obj").string(), "nofaces.obj", dir);
  write_heightmap(dir / "tiny.png", 1, 1);
  expect_refused((dir / "tiny.png").string(), "tiny.png", dir);
  write_text(dir / "g.asc",
             "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n1 2 3\n4 5 6\n");
  expect_refused((dir / "g.asc").string(), "g.asc:7:", dir);
}

TEST(BadInput, SceneMistakes) {
  auto dir = testing::temp_folder();
  write_heightmap(dir / "dem.png", 16, 16);
  auto scene = [&](const std::string& name, const std::string& extra) {
    write_text(dir / name, "terrain:\n  source: dem.png\n" + extra);
    return (dir / name).string();
  };
  expect_refused(scene("key.yaml", "rendr:\n  width: 10\n"), "key.yaml:3:1: unknown key 'rendr'",
                 dir);
  expect_refused(scene("type.yaml", "render:\n  width: [1, 2]\n"), "type.yaml:4:10:", dir);
  expect_refused(scene("zero.yaml", "render:\n  width: 0\n"), "zero.yaml:4:10:", dir);
  expect_refused(scene("huge.yaml", "render:\n  width: 65536\n  height: 65536\n"), "max_memory_mb",
                 dir);
  expect_refused(scene("frames.yaml", "render:\n  frames: 24-1\n"), "frames.yaml:4:11:", dir);
}

TEST(BadInput, CommandLineMistakes) {
  auto dir = testing::temp_folder();
  write_heightmap(dir / "dem.png", 16, 16);
  std::string dem = (dir / "dem.png").string();
  expect_refused(dem + " -f 24-1", "24-1", dir);
  expect_refused(dem + " --set render.width=0", "--set render.width=0", dir);
  expect_refused(dem + " --set render.height=abc", "render.height", dir);
  expect_refused(dem, "does not exist", dir, (dir / "no_such_folder" / "out.exr").string());
  expect_refused(dem + " -f 1-3", "no frame token", dir);
  // Found before any frame is rendered, so no frame is written either.
  expect_refused(dem + " --stats " + (dir / "no_such_folder" / "s.json").string(), "stats folder",
                 dir);
  Result usage = run("render", dir);
  EXPECT_EQ(usage.status, 2);
  Result unknown = run("paint --everything", dir);
  EXPECT_EQ(unknown.status, 2);
}

TEST(BadInput, InputsAreNeverOverwritten) {
  auto dir = testing::temp_folder();
  write_heightmap(dir / "dem.exr", 16, 16);
  std::string before = read_bytes(dir / "dem.exr");
  Result r = run("render " + (dir / "dem.exr").string() + " -o " + (dir / "dem.exr").string(), dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(read_bytes(dir / "dem.exr"), before);
}

// Every path tsun writes (frames, previews, stats, cache, paint2d's mesh guide) is checked
// against every file it read, by what the file is: through a symlink too. Before, --stats
// replaced the scene with JSON and --cache wrote a surface cache over the DEM.
TEST(BadInput, NoOutputOverwritesAnyInput) {
  auto dir = testing::temp_folder();
  write_heightmap(dir / "dem.png", 16, 16);
  write_text(dir / "cam.chan", "1 0 50 60 -20 0 0 40\n");
  write_text(dir / "s.yaml",
             "terrain: {source: dem.png}\ncamera: {file: cam.chan}\n"
             "styles: [{style: outline}, {style: hemp_fiber}]\n");
  fs::create_symlink(dir / "s.yaml", dir / "link.json");
  fs::create_symlink(dir / "dem.png", dir / "link.tsurf");
  fs::create_symlink(dir / "s.yaml", dir / "link.exr");
  const std::string scene = (dir / "s.yaml").string();
  const std::string before_scene = read_bytes(dir / "s.yaml"),
                    before_dem = read_bytes(dir / "dem.png"),
                    before_cam = read_bytes(dir / "cam.chan");
  struct Case {
    std::string args, named;
  };
  const std::string out = " -o " + (dir / "f.exr").string();
  for (const Case& c : std::vector<Case>{
           {scene + out + " --stats " + scene, "s.yaml"},
           {scene + out + " --stats " + (dir / "link.json").string(), "link.json"},
           {scene + out + " --stats " + (dir / "cam.chan").string(), "cam.chan"},
           {scene + out + " --cache " + (dir / "dem.png").string(), "dem.png"},
           {scene + out + " --cache " + (dir / "link.tsurf").string(), "link.tsurf"},
           {scene + out + " --preview " + (dir / "dem.png").string(), "dem.png"},
           {scene + " -o " + (dir / "link.exr").string(), "link.exr"},
       }) {
    Result r = run("render " + c.args + " --progress none", dir);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find("refusing to overwrite"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << r.err;
  }
  Result prep = run("prepare " + scene + " --stats " + (dir / "dem.png").string(), dir);
  EXPECT_EQ(prep.status, 2) << prep.err;
  prep = run("prepare " + scene + " --cache " + (dir / "link.json").string(), dir);
  EXPECT_EQ(prep.status, 2) << prep.err;
  EXPECT_EQ(read_bytes(dir / "s.yaml"), before_scene);
  EXPECT_EQ(read_bytes(dir / "dem.png"), before_dem);
  EXPECT_EQ(read_bytes(dir / "cam.chan"), before_cam);
  EXPECT_FALSE(fs::exists(dir / "f.exr"));
  // paint2d's mesh guide against its painting file and picture.
  const std::string painting = std::string(TSUN_SOURCE_DIR) + "/samples/paint2d/altai.yaml";
  fs::copy_file(painting, dir / "altai.yaml");
  fs::copy_file(std::string(TSUN_SOURCE_DIR) + "/samples/paint2d/altai_1280x720.jpg",
                dir / "altai_1280x720.jpg");
  const std::string picture_before = read_bytes(dir / "altai_1280x720.jpg");
  Result mesh = run("paint2d " + (dir / "altai.yaml").string() + " -o " + (dir / "p.exr").string() +
                        " --mesh " + (dir / "altai_1280x720.jpg").string(),
                    dir);
  EXPECT_EQ(mesh.status, 2) << mesh.err;
  EXPECT_EQ(read_bytes(dir / "altai_1280x720.jpg"), picture_before);
}

}  // namespace
}  // namespace tsun::e2e
