// Writing a painting: the preview, made beside the EXR's write, is the file write_preview gives,
// and lands only once the EXR has.
#include "tsun/output/painting.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tsun/core/error.h"
#include "tsun/output/colour.h"
#include "test_files.h"

namespace tsun {
namespace {

namespace fs = std::filesystem;

Painting small_painting() {
  const int W = 48, H = 32;
  Canvas canvas(W, H, {"outline"});
  Grid<float> ink(W, H, 0.0f);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) ink.at(x, y) = float(x * y) / float(W * H);
  canvas.set_layer(0, std::move(ink));
  return compose(std::move(canvas), V3f(0.8f, 0.75f, 0.6f), V3f(0.01f, 0.01f, 0.01f));
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Painting, ThePreviewMadeBesideTheExrIsWritePreviewsFileAndLandsOnlyWithIt) {
  const ColourManager colour(find_ocio_config(""));
  const Painting p = small_painting();
  ExrHeader h;
  h.colour_space = colour.working_space();
  const fs::path dir = testing::temp_folder();
  for (const char* ext : {".png", ".jpg"}) {
    const fs::path exr = dir / "frame.exr", preview = dir / (std::string("frame") + ext);
    const fs::path alone = dir / (std::string("alone") + ext);
    write_painting(p, {}, h, exr.string(), preview.string(), colour);
    write_preview(alone.string(), p.width(), p.height(), p.r.data(), p.g.data(), p.b.data(),
                  colour);
    ASSERT_TRUE(fs::exists(exr));
    EXPECT_FALSE(bytes_of(preview).empty()) << ext;
    EXPECT_EQ(bytes_of(preview), bytes_of(alone)) << ext;
    // An EXR that cannot be written (its folder is not there): no preview either.
    const fs::path lost = dir / (std::string("lost") + ext);
    EXPECT_THROW(write_painting(p, {}, h, (dir / "no_folder" / "frame.exr").string(),
                                lost.string(), colour),
                 Failure);
    EXPECT_FALSE(fs::exists(lost)) << ext;
  }
  for (const auto& entry : fs::directory_iterator(dir))  // no temporaries left behind
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace tsun
