// Issue 15: six ts'un a painter can tell apart. On each of the shared real DEMs (real_dems.h: the
// default camera, 960x540), each texture style is rendered alone over the outline, and its own
// layer is measured (tests/support/mark_metrics.h; `build/bin/tsun_look FRAME.exr --marks LAYER`
// prints the same figures) against the goals for it, and against the other styles. The
// figures of every style are printed as a table, whatever passes.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "mark_metrics.h"
#include "real_dems.h"
#include "run_tsun.h"

namespace tsun::e2e {
namespace {

constexpr const char* kTextures[] = {"hemp_fiber", "lotus_leaf", "axe_cut",
                                     "raindrop",   "mi_dot",     "boneless"};

struct Alone {
  look::MarkMetrics marks;
  int strokes = 0;  // --stats
  double stroke_length = NAN, stroke_width = NAN;
  double seconds = 0;
};

double or_nan(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : NAN;
}

// Each texture style alone over the outline on `dem`, in one folder (one surface cache).
std::map<std::string, Alone> render_alone(const Dem& dem, const std::filesystem::path& dir) {
  std::map<std::string, Alone> out;
  for (const char* style : kTextures) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string scene = testing::write_text(dir / (std::string(style) + ".yaml"),
                                                  dem_scene(dem, {"outline", style}));
    const std::string exr = (dir / (std::string(style) + ".exr")).string();
    const std::string stats = (dir / (std::string(style) + ".json")).string();
    Result r = run("render " + scene + " --progress none --set output.preview= -o " + exr +
                       " --stats " + stats,
                   dir);
    EXPECT_EQ(r.status, 0) << style << ": " << r.err;
    if (r.status != 0) continue;
    Alone& a = out[style];
    a.marks = look::measure_marks(look::read_frame(exr), style);
    const auto j = nlohmann::json::parse(testing::read_bytes(stats));
    const auto& s = j["frames"][0]["styles"][style];
    a.strokes = s.value("strokes", 0);
    a.stroke_length = or_nan(s["median_length_px"]);
    a.stroke_width = or_nan(s["median_width_px"]);
    a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return out;
}

// One row per style: the figures the goals are judged by, and the strokes as --stats gives them.
void print_table(const Dem& dem, const std::map<std::string, Alone>& alone) {
  const double to_1080 = 1080.0 / dem.height;
  std::printf(
      "\n%-10s %-10s %6s %6s %6s %6s %6s %7s %7s %6s %6s %6s %5s %6s %6s %6s %6s %6s %6s %7s %6s "
      "%5s\n",
      "dem", "style", "cover", "width", "mwidth", "pwidth", "nearM", "nearM1k", "nearA1k", "aspect",
      "horiz", "vert", "orien", "smooth", "silh", "steep", "st/lv", "strok", "len", "len1k",
      "swidth", "sec");
  for (const auto& [style, a] : alone) {
    const look::MarkMetrics& m = a.marks;
    std::printf(
        "%-10s %-10s %6.3f %6.2f %6.2f %6.2f %6.1f %7.1f %7.1f %6.2f %6.2f %6.2f %5zu %6.3f %6.2f "
        "%6.2f %6.2f %6d %6.1f %7.1f %6.2f %5.1f\n",
        dem.name, style.c_str(), m.cover, m.layer_width, m.mean_width, m.mean_width_plain,
        m.median_near_length, m.median_near_length * to_1080, m.near_length * to_1080,
        m.median_aspect, m.horizontal_share, m.vertical_share, m.oriented, m.smoothness,
        m.silhouette.ratio, m.silhouette.steep_ratio, m.silhouette.steep_to_level, a.strokes,
        a.stroke_length, a.stroke_length * to_1080, a.stroke_width, a.seconds);
  }
  std::fflush(stdout);
}

// Issue 15's goals not yet met, per DEM (the note on the issue says why). Each is reported
// with its figures; meeting one fails the test until it is taken off this list.
const std::set<std::string> kOpenGoals = {};

class Goals {
 public:
  explicit Goals(std::string dem) : dem_(std::move(dem)) {}
  void at_least(const std::string& goal, double value, double bound) {
    check(goal, value >= bound, value, ">=", bound);
  }
  void at_most(const std::string& goal, double value, double bound) {
    check(goal, value <= bound, value, "<=", bound);
  }

 private:
  void check(const std::string& goal, bool met, double value, const char* op, double bound) {
    const std::string key = dem_ + ": " + goal;
    const bool open = kOpenGoals.count(key) > 0;
    if (!met && open)
      std::printf("open goal (issue 15) %s: %.4g, wants %s %.4g\n", key.c_str(), value, op, bound);
    else if (!met)
      ADD_FAILURE() << key << ": " << value << ", wants " << op << " " << bound;
    else if (open)
      ADD_FAILURE() << key << " is met now (" << value << " " << op << " " << bound
                    << "): take it off kOpenGoals";
  }
  std::string dem_;
};

class StylesApart : public ::testing::TestWithParam<Dem> {};

TEST_P(StylesApart, EachStyleMeetsItsGoalsAndIsToldFromTheOthers) {
  const Dem& dem = GetParam();
  const std::map<std::string, Alone> alone = render_alone(dem, testing::temp_folder());
  print_table(dem, alone);
  for (const char* style : kTextures) ASSERT_TRUE(alone.count(style)) << style;
  auto marks = [&](const char* style) { return alone.at(style).marks; };
  const look::MarkMetrics hemp = marks("hemp_fiber"), lotus = marks("lotus_leaf"),
                          axe = marks("axe_cut"), rain = marks("raindrop"), mi = marks("mi_dot"),
                          boneless = marks("boneless");
  const double to_1080 = 1080.0 / dem.height;

  // The goals of issue 15, each style alone at its defaults. NaN (nothing to measure) fails.
  // Goals not yet met on a DEM are listed in kOpenGoals: they are reported, not failed, and the
  // test fails as soon as one is met (so the list only shrinks) or another one breaks.
  Goals goals(dem.name);
  // Hemp-fiber: near strokes at least 40 px long at 1080 lines: the median length of its marks on
  // the nearest 40% of the terrain (each mark once), scaled from this frame's lines to 1080. The
  // table also gives near_length (by area: merged bundles lengthen it) and --stats' median stroke
  // length (the strokes as asked of the brush, near and far).
  goals.at_least("hemp_fiber near length", hemp.median_near_length * to_1080, 40);
  // Axe-cut: mean mark width at least 2.5x hemp-fiber's (the width: 2 x area / boundary
  // of all the layer's pixels above 0.1), each mark no longer than 4x its width (the median).
  goals.at_least("axe_cut width", axe.layer_width, 2.5 * hemp.layer_width);
  goals.at_most("axe_cut aspect", axe.median_aspect, 4);
  // Lotus-leaf covers at least 8% of the terrain alone.
  goals.at_least("lotus_leaf cover", lotus.cover, 0.08);
  // Raindrop: at least 60% of its (oriented) marks within 30 degrees of vertical.
  goals.at_least("raindrop upright", rain.vertical_share, 0.6);
  // Mi-dot: at least 70% of its marks within 15 degrees of horizontal; covers at least 15%.
  goals.at_least("mi_dot level", mi.horizontal_share, 0.7);
  goals.at_least("mi_dot cover", mi.cover, 0.15);
  // Boneless: a smooth wash, darkest at the silhouette, on the steep sides too (here: the mean
  // within N px of the sky at least 1.2x the mean from 2N to 6N px, N = 10 at 540 lines).
  goals.at_most("boneless smoothness", boneless.smoothness, 0.04);
  goals.at_least("boneless silhouette", boneless.silhouette.ratio, 1.2);
  if (boneless.silhouette.steep_near_pixels >= 200)  // the DEM shows steep sides against the sky
    goals.at_least("boneless steep silhouette", boneless.silhouette.steep_ratio, 1.2);
  else
    std::printf("%s: no steep sides against the sky (%zu px)\n", dem.name,
                boneless.silhouette.steep_near_pixels);

  // Told apart. The widths of the three line styles differ clearly (by at least a quarter).
  const std::pair<const char*, const char*> pairs[] = {
      {"axe_cut", "hemp_fiber"}, {"axe_cut", "lotus_leaf"}, {"lotus_leaf", "hemp_fiber"}};
  for (const auto& [a, b] : pairs) {
    const double wa = marks(a).layer_width, wb = marks(b).layer_width;
    goals.at_least(std::string(a) + " against " + b + " width", std::max(wa, wb),
                   1.25 * std::min(wa, wb));
  }
  // Mi-dot's marks are level where raindrop's are upright, each by far (30 points of share).
  goals.at_least("mi_dot against raindrop level", mi.horizontal_share, rain.horizontal_share + 0.3);
  goals.at_least("raindrop against mi_dot upright", rain.vertical_share, mi.vertical_share + 0.3);
  // Hemp-fiber's marks are long lines, axe-cut's and raindrop's short: twice their length/width.
  goals.at_least("hemp_fiber against axe_cut aspect", hemp.median_aspect, 2 * axe.median_aspect);
  goals.at_least("hemp_fiber against raindrop aspect", hemp.median_aspect, 2 * rain.median_aspect);
  // The wash is smoother than any texture by far (half their roughness or less).
  for (const char* style : kTextures)
    if (std::string(style) != "boneless")
      goals.at_most(std::string("boneless against ") + style + " smoothness", boneless.smoothness,
                    0.5 * marks(style).smoothness);
  // --stats counts the strokes each style painted.
  for (const char* style : kTextures) EXPECT_GT(alone.at(style).strokes, 0) << style;
}

INSTANTIATE_TEST_SUITE_P(RealDems, StylesApart, ::testing::Values(kKarakoram, kLiRiver, kStHelens),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace tsun::e2e
