// `tsun paint2d`: the sample paints, its layers add up, and bad painting files are refused at
// their line and column with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

std::string sample() {
  return std::string(TSUN_SOURCE_DIR) + "/samples/paint2d/altai.yaml";
}

TEST(Paint2d, TheSamplePaintsItsLayersAndTheyAddUp) {
  auto dir = testing::temp_folder();
  const fs::path out = dir / "a.exr", preview = dir / "a.png", mesh = dir / "mesh.png";
  Result r = run("paint2d " + sample() + " -o " + out.string() + " --preview " + preview.string() +
                     " --mesh " + mesh.string() + " --threads 1",
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(preview));
  EXPECT_TRUE(fs::exists(mesh));
  Exr e = read_exr(out);
  const int ink = e.channel("ink.Y");
  std::vector<int> layers;
  for (const char* l : {"outline.Y", "hemp_fiber.Y", "axe_cut.Y"}) {
    layers.push_back(e.channel(l));
    ASSERT_GE(layers.back(), 0) << l;
  }
  for (const char* c : {"R", "G", "B", "A", "water.Y", "luminance.Y"})
    EXPECT_GE(e.channel(c), 0) << c;
  EXPECT_EQ(e.spec.width, 1280);
  EXPECT_EQ(e.spec.height, 720);
  std::vector<double> total(layers.size(), 0);
  for (size_t p = 0; p < size_t(e.spec.width) * e.spec.height; ++p) {
    double sum = 0;
    for (size_t l = 0; l < layers.size(); ++l)
      sum += e.at(p, layers[l]), total[l] += e.at(p, layers[l]);
    ASSERT_NEAR(e.at(p, ink), sum, 1e-5);
  }
  for (double t : total) EXPECT_GT(t, 0);
  // The same pixels with two threads.
  const fs::path two = dir / "b.exr";
  ASSERT_EQ(run("paint2d " + sample() + " -o " + two.string() + " --threads 2", dir).status, 0);
  EXPECT_EQ(read_exr(two).pixels, e.pixels);
}

// A painting file on the sample's picture with one region, `region` replacing its lines.
std::string painting(const fs::path& dir, const std::string& name, const std::string& region) {
  const std::string picture = std::string(TSUN_SOURCE_DIR) + "/samples/paint2d/altai_1280x720.jpg";
  return testing::write_text(dir / name, "picture: " + picture + "\nregions:\n" + region);
}

const std::string kContour =
    "    contour: [[100, 100], [300, 100], [300, 300], [100, 300], [100, 100]]\n";
const std::string kCorners =
    "    corners: {lu: [110, 110], ru: [290, 110], rd: [290, 290], ld: [110, 290]}\n";

TEST(Paint2d, BadPaintingFilesAreRefusedAtTheirPlace) {
  auto dir = testing::temp_folder();
  const std::string out = (dir / "o.exr").string();
  auto refused = [&](const std::string& name, const std::string& region, const std::string& says) {
    expect_refused_command("paint2d " + painting(dir, name, region) + " -o " + out,
                           name + ":" + says, dir, out);
  };
  refused("open.yaml",
          "  - style: hemp_fiber\n"
          "    contour: [[100, 100], [300, 100], [300, 300], [100, 300]]\n" +
              kCorners,
          "4:51: regions[0].contour is open: its last point [100, 300] must repeat the first");
  refused("crossing.yaml",
          "  - style: hemp_fiber\n"
          "    contour: [[100, 100], [300, 300], [300, 100], [100, 300], [100, 100]]\n" +
              kCorners,
          "4:14: regions[0].contour crosses itself");
  refused("corner.yaml",
          "  - style: axe_cut\n" + kContour +
              "    corners: {lu: [110, 110], ru: [1500, 110], rd: [290, 290], ld: [110, 290]}\n",
          "5:35: regions[0].corners.ru [1500, 110] is outside the picture (1280 x 720)");
  refused("length.yaml", "  - style: hemp_fiber\n" + kContour + kCorners + "    length: 12\n",
          "6:13: regions[0].length = 12 is out of range [1, 10]");
  refused("style.yaml", "  - style: ox_hair\n" + kContour + kCorners,
          "3:12: regions[0].style = 'ox_hair' is not one of: hemp_fiber, axe_cut");
  // A picture that is not there, and output over the picture.
  expect_refused_command(
      "paint2d " + testing::write_text(dir / "nopic.yaml", "picture: none.png\nregions: []\n") +
          " -o " + out,
      "nopic.yaml:1:10: no such picture", dir, out);
}

TEST(Paint2d, ThePictureIsNeverOverwritten) {
  auto dir = testing::temp_folder();
  fs::copy_file(std::string(TSUN_SOURCE_DIR) + "/samples/paint2d/altai_1280x720.jpg",
                dir / "pic.jpg");
  const std::string before = testing::read_bytes(dir / "pic.jpg");
  const std::string file = testing::write_text(
      dir / "p.yaml", "picture: pic.jpg\nregions:\n  - style: hemp_fiber\n" + kContour + kCorners);
  Result r = run("paint2d " + file + " -o " + (dir / "o.exr").string() + " --preview " +
                     (dir / "pic.jpg").string(),
                 dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(testing::read_bytes(dir / "pic.jpg"), before);
}

TEST(Paint2d, TheDocsReferenceIsTheGeneratedOne) {
  expect_generated_section("docs/paint2d.md", "paint2d", "paint2d --reference",
                           testing::temp_folder());
}

}  // namespace
}  // namespace tsun::e2e
