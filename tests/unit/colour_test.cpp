#include "tsun/output/colour.h"

#include <gtest/gtest.h>

#include "tsun/core/error.h"

namespace tsun {
namespace {

const std::string kConfig = std::string(TSUN_SOURCE_DIR) + "/config/ocio/config.ocio";

TEST(Colour, ShippedConfigWorksInACEScg) {
  ColourManager c(kConfig);
  EXPECT_EQ(c.working_space(), "ACEScg");
  EXPECT_EQ(c.display(), "sRGB");
  // sRGB white is the working space's white; sRGB 0.5 is linear 0.214.
  V3f white = c.picked_to_working({1, 1, 1});
  EXPECT_NEAR(white.x, 1, 2e-3);
  EXPECT_NEAR(white.y, 1, 2e-3);
  EXPECT_NEAR(white.z, 1, 2e-3);
  V3f grey = c.picked_to_working({0.5, 0.5, 0.5});
  EXPECT_NEAR(grey.y, 0.2140, 2e-3);
  // Pure sRGB red is inside AP1: positive in every channel, mostly red.
  V3f red = c.picked_to_working({1, 0, 0});
  EXPECT_GT(red.x, red.y);
  EXPECT_GT(red.y, 0);
  auto chroma = c.chromaticities();
  EXPECT_FLOAT_EQ(chroma[0], 0.713f);
}

TEST(Colour, DisplayTransformUndoesThePickedEncoding) {
  ColourManager c(kConfig);
  // Picked sRGB -> working -> the sRGB display (Standard view) is the identity.
  std::vector<float> rgb;
  for (double v : {1.0, 0.5, 0.18}) {
    V3f w = c.picked_to_working({v, v * 0.9, v * 0.8});
    rgb.insert(rgb.end(), {w.x, w.y, w.z});
  }
  c.working_to_display(rgb);
  const double expected[] = {1.0, 0.9, 0.8, 0.5, 0.45, 0.4, 0.18, 0.162, 0.144};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(rgb[i], expected[i], 2e-3) << i;
}

TEST(Colour, DisplayTransformOfAFrameIsEachPixelsAlone) {
  // A frame is worked a run of pixels at a time: every pixel, the last run's ragged end too,
  // must come out as it does on its own.
  ColourManager c(kConfig);
  const size_t pixels = 3 * 4096 + 77;
  std::vector<float> frame(pixels * 3);
  for (size_t i = 0; i < frame.size(); ++i) frame[i] = float((i * 7919) % 1000) / 700.0f;
  std::vector<float> alone = frame;
  c.working_to_display(frame);
  for (size_t p = 0; p < pixels; p += 409) {
    std::vector<float> one(alone.begin() + long(p * 3), alone.begin() + long(p * 3 + 3));
    c.working_to_display(one);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(frame[p * 3 + k], one[k]) << p;
  }
  for (size_t p = pixels - 5; p < pixels; ++p) {
    std::vector<float> one(alone.begin() + long(p * 3), alone.begin() + long(p * 3 + 3));
    c.working_to_display(one);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(frame[p * 3 + k], one[k]) << p;
  }
}

TEST(Colour, BadConfigIsAnInputError) {
  EXPECT_THROW(ColourManager("/nonexistent.ocio"), InputError);
  EXPECT_THROW(find_ocio_config("/nonexistent.ocio"), InputError);
}

}  // namespace
}  // namespace tsun
