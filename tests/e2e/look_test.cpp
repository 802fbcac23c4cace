// Issue 14: frames that read as ink paintings, as a new user makes them: a bare real DEM, the
// default (painter's) camera, every style at its defaults, 960x540 and 1920x1080. Each goal is
// measured from the EXR (tests/support/look_metrics.h; `build/bin/tsun_look FRAME.exr [LAYER]`
// prints the same numbers). A style alone is judged by its own layer of the combined frame.
#include <gtest/gtest.h>

#include <string>

#include "look_metrics.h"
#include "real_dems.h"
#include "run_tsun.h"

namespace tsun::e2e {
namespace {

const Dem kDems[] = {
    kKarakoram,
    kLiRiver,
    kStHelens,
    at_size(kKarakoram, "karakoram_1080", 1920, 1080),
    at_size(kLiRiver, "li_river_1080", 1920, 1080),
    at_size(kStHelens, "st_helens_1080", 1920, 1080),
};  // the goals hold at 960x540 and at 1920x1080

constexpr const char* kStyles[] = {"outline",  "hemp_fiber", "lotus_leaf", "axe_cut",
                                   "raindrop", "mi_dot",     "boneless"};

look::Frame render_all_styles(const Dem& dem, const std::filesystem::path& dir) {
  const std::string scene =
      dem_scene(dem, std::vector<std::string>(std::begin(kStyles), std::end(kStyles)));
  const std::string file = testing::write_text(dir / "scene.yaml", scene);
  const std::string out = (dir / "frame.exr").string();
  Result r = run("render " + file + " --progress none -o " + out, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  return look::read_frame(out);
}

class Look : public ::testing::TestWithParam<Dem> {};

TEST_P(Look, ReadsAsAnInkPainting) {
  const Dem& dem = GetParam();
  const look::Frame f = render_all_styles(dem, testing::temp_folder());
  const look::Metrics all = look::measure(f);
  SCOPED_TRACE(dem.name);
  // A painter's framing: the mountains fill the frame.
  EXPECT_GE(all.terrain_fill, 0.65);
  // Distance: the far plane pale, never black.
  EXPECT_LE(all.far_to_near, 0.5);
  EXPECT_LE(all.far_dark, 0.01);
  // Texture follows the light: far more of it on dark rock than on lit.
  EXPECT_GE(all.texture_dark_to_lit, 2.0);
  // Ink range: near-black accents.
  EXPECT_GE(all.ink_p99, 0.85);
  // The light has a painter's range, and texture covers the dark rock.
  EXPECT_LT(all.luminance_p5, 0.35);
  EXPECT_GE(all.texture_dark_cover, 0.45);
  // Each style alone: its own layer pales with distance too, and is never black far away.
  for (const char* style : kStyles) {
    ASSERT_TRUE(f.layers.count(style)) << style;
    const look::Metrics m = look::measure(f, &f.layers.at(style));
    EXPECT_LE(m.far_dark, 0.01) << style;
    EXPECT_LE(m.far_to_near, 0.5) << style;
  }
}

INSTANTIATE_TEST_SUITE_P(RealDems, Look, ::testing::ValuesIn(kDems),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tsun::e2e
