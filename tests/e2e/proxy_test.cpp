// Issue 19: a frame at half the size is the same painting, smaller. Each sample's frame 1 at
// 1920x1080 and, by render.scale, at 960x540; the large one averaged 2x2 down (scale_metrics.h).
#include <gtest/gtest.h>

#include <string>

#include "run_tsun.h"
#include "scale_metrics.h"
#include "test_files.h"

namespace tsun::e2e {
namespace {

struct Shot {
  const char* name;
  const char* scene;  // under samples/
};

// SMALL at `small_scale` of 1920x1080, LARGE at twice that.
look::ScaleComparison compare(const Shot& shot, const std::filesystem::path& dir,
                              double small_scale = 0.5) {
  const std::string scene = std::string(TSUN_SOURCE_DIR) + "/samples/" + shot.scene;
  auto render = [&](const char* name, const std::string& size) {
    const std::string exr = (dir / (std::string(name) + ".####.exr")).string();
    Result r = run("render " + scene + " -f 1 --progress none --set output.preview= " + size +
                       " --set \"output.cryptomatte=[stroke]\" -o " + exr,
                   dir);
    EXPECT_EQ(r.status, 0) << r.err;
    return (dir / (std::string(name) + ".0001.exr")).string();
  };
  const std::string size = "--set render.width=1920 --set render.height=1080 --set render.scale=";
  const std::string large = render("large", size + std::to_string(2 * small_scale));
  const std::string small = render("small", size + std::to_string(small_scale));
  return look::compare_scales(look::read_frame(small), look::read_frame(large),
                              look::stroke_names(small), look::stroke_names(large));
}

// Issue 19's goals for two sizes of one painting.
void expect_same_painting(const char* name, const look::ScaleComparison& c) {
  std::printf("%s: blurred ink difference %.3f, ids %.3f / %.3f, layer means", name,
              c.blurred_ink_mad, c.ids_small_in_large, c.ids_large_in_small);
  for (const auto& [layer, ratio] : c.layer_mean_ratio)
    std::printf(" %s %.3f", layer.c_str(), ratio);
  std::printf("\n");
  ASSERT_FALSE(c.layer_mean_ratio.empty());
  // Each layer's ink within 5%.
  for (const auto& [layer, ratio] : c.layer_mean_ratio) {
    EXPECT_GE(ratio, 0.95) << layer;
    EXPECT_LE(ratio, 1.05) << layer;
  }
  // Placement and tone: after a 3-pixel blur, ink.Y differs by at most 10% of its mean.
  EXPECT_LE(c.blurred_ink_mad, 0.10);
  // The same strokes, named alike.
  EXPECT_GE(c.ids_small_in_large, 0.9);
  EXPECT_GE(c.ids_large_in_small, 0.9);
}

class Proxy : public ::testing::TestWithParam<Shot> {};

TEST_P(Proxy, HalfTheSizeIsTheSamePainting) {
  expect_same_painting(GetParam().name, compare(GetParam(), testing::temp_folder()));
}

// 1920x1080 against 3840x2160 (named _2160: the sanitized suite leaves them to the release run).
class FourK : public ::testing::TestWithParam<Shot> {};

TEST_P(FourK, IsTheSamePaintingLarger) {
  expect_same_painting(GetParam().name, compare(GetParam(), testing::temp_folder(), 1));
}

INSTANTIATE_TEST_SUITE_P(Samples, FourK,
                         ::testing::Values(Shot{"li_river_2160", "li_river/li_river_tsun.yaml"},
                                           Shot{"karakoram_2160", "karakoram/karakoram.yaml"}),
                         [](const auto& info) { return std::string(info.param.name); });

// Named _1080: the sanitized suite leaves the 1920x1080 frames to the release run.
INSTANTIATE_TEST_SUITE_P(Samples, Proxy,
                         ::testing::Values(Shot{"li_river_1080", "li_river/li_river_tsun.yaml"},
                                           Shot{"karakoram_1080", "karakoram/karakoram.yaml"}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tsun::e2e
