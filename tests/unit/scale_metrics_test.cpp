// The measure of issue 19 (tests/support/scale_metrics.h) on frames whose answer is known: a
// picture and the same picture drawn at twice the size, and the same with its ink moved.
#include <gtest/gtest.h>

#include <cmath>

#include "scale_metrics.h"
#include "test_files.h"

namespace tsun::look {
namespace {

// A w x h frame with one ink layer holding a soft disc of ink (radius r, at cx, cy, in units
// of the frame's width, so the same disc at any size).
Frame disc_frame(int w, int h, double cx, double cy, double r) {
  Frame f;
  f.width = w, f.height = h;
  std::vector<float> ink(size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w, v = (y + 0.5) / w;
      const double d = std::hypot(u - cx, v - cy) / r;
      ink[size_t(y) * w + x] = float(d < 1 ? 0.5 * (1 + std::cos(M_PI * d)) : 0.0);
    }
  f.ink = ink, f.layers["wash"] = ink;
  f.depth.assign(ink.size(), 1.0f), f.luminance.assign(ink.size(), 0.5f);
  return f;
}

TEST(ScaleMetrics, TheSamePictureAtTwiceTheSizeMeasuresAsTheSame) {
  const Frame small = disc_frame(96, 54, 0.5, 0.28, 0.2),
              large = disc_frame(192, 108, 0.5, 0.28, 0.2);
  const ScaleComparison c =
      compare_scales(small, large, {"wash/1", "wash/2"}, {"wash/1", "wash/2"});
  EXPECT_NEAR(c.layer_mean_ratio.at("wash"), 1.0, 0.01);
  EXPECT_LT(c.blurred_ink_mad, 0.01);
  EXPECT_DOUBLE_EQ(c.ids_small_in_large, 1.0);
  EXPECT_DOUBLE_EQ(c.ids_large_in_small, 1.0);
}

TEST(ScaleMetrics, MovedOrPalerInkAndOtherStrokesShow) {
  const Frame small = disc_frame(96, 54, 0.5, 0.28, 0.2);
  // Moved by a tenth of the frame: the tone is the same, the placement is not.
  const ScaleComparison moved =
      compare_scales(small, disc_frame(192, 108, 0.6, 0.28, 0.2), {"a", "b", "c", "d"}, {"a", "e"});
  EXPECT_NEAR(moved.layer_mean_ratio.at("wash"), 1.0, 0.01);
  EXPECT_GT(moved.blurred_ink_mad, 0.3);
  EXPECT_DOUBLE_EQ(moved.ids_small_in_large, 0.25);
  EXPECT_DOUBLE_EQ(moved.ids_large_in_small, 0.5);
  // A larger disc in the large frame: the small frame carries less ink.
  const ScaleComparison paler = compare_scales(small, disc_frame(192, 108, 0.5, 0.28, 0.25));
  EXPECT_LT(paler.layer_mean_ratio.at("wash"), 0.8);
  EXPECT_TRUE(std::isnan(paler.ids_small_in_large));  // no manifests: nothing to say
  EXPECT_THROW(compare_scales(small, small), std::runtime_error);
}

TEST(ScaleMetrics, HalvingAveragesEachTwoByTwoBlock) {
  const std::vector<float> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // 4 x 3
  const std::vector<float> h = halve(v, 4, 3);                        // the last row is dropped
  ASSERT_EQ(h.size(), 2u);
  EXPECT_FLOAT_EQ(h[0], (1 + 2 + 5 + 6) / 4.0f);
  EXPECT_FLOAT_EQ(h[1], (3 + 4 + 7 + 8) / 4.0f);
  const std::vector<float> b = blur3({0, 0, 0, 0, 9, 0, 0, 0, 0}, 3, 3);
  EXPECT_FLOAT_EQ(b[4], 1.0f);         // the centre: nine pixels
  EXPECT_FLOAT_EQ(b[0], 9.0f / 4.0f);  // a corner: four
}

TEST(ScaleMetrics, StrokeNamesComeFromTheCryptoStrokeManifestOnly) {
  const auto dir = testing::temp_folder();
  const std::string path = (dir / "m.exr").string();
  OIIO::ImageSpec spec(2, 1, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"ink.Y"};
  spec.attribute("cryptomatte/15cb142/name", "CryptoStroke");
  spec.attribute("cryptomatte/15cb142/manifest",
                 R"({"outline/7":"0c27f059","wash/12":"a64c7f11"})");
  spec.attribute("cryptomatte/081a82a/name", "CryptoStyle");
  spec.attribute("cryptomatte/081a82a/manifest", R"({"outline":"21e8b374"})");
  auto out = OIIO::ImageOutput::create("openexr");
  const float pixels[2] = {0, 1};
  ASSERT_TRUE(out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels) &&
              out->close());
  EXPECT_EQ(stroke_names(path), (std::set<std::string>{"outline/7", "wash/12"}));
}

}  // namespace
}  // namespace tsun::look
