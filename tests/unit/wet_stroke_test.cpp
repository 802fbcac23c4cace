// Wet strokes on Hsuan paper keep their ink inside (issue 14, "Ink range"): the fibres feather
// a stroke's edge but never cut white lines across it. Thesis 4.1: a papel the ink passes
// through keeps water in proportion to its fibres (Absorbency(p) ~ N ~ Q), and some of the ink
// is deposited in the holes along the way, so where fibres run the paper holds more ink, not less.
//
// Each stroke is painted twice, on a layer of its own: with diffusion off (the brush's deposit,
// the stroke's footprint) and with the paper's default diffusion. Inside the footprint eroded by
// 2 px, the diffused ink is measured against the stroke's median there.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tsun/brush/strokes_file.h"
#include "tsun/paper/blot.h"
#include "tsun/render/ink.h"

namespace fs = std::filesystem;

namespace tsun {
namespace {

// Wet strokes at the scale of a 1080-line frame: vertical strokes 8, 14 and 20 px wide, a
// sheep-hair stroke with the wetness of thesis Fig 4.7's dilute one, and a slanted one.
const char* kStrokes = R"(
paper: {width: 760, height: 420, preset: %s}
seed: 14
layers: [narrow, middle, wide, sheep, slanted]
brush: {preset: mixed, dry_out: 0, wetness: 220, ink_decreasing: 0.2}
strokes:
  - {layer: narrow, id: 1, tension: 0.2, a: 3, b: 4, pressure: 1,
     points: [[40, 120], [120, 60], [220, 80], [320, 40]]}
  - {layer: middle, id: 2, tension: 0.2, a: 4, b: 7, pressure: 1,
     points: [[40, 220], [150, 160], [260, 200], [350, 150]]}
  - {layer: wide, id: 3, tension: 0.2, a: 5, b: 10, pressure: [1, 0.9, 1, 0.9],
     points: [[420, 60], [470, 160], [560, 210], [720, 190]]}
  - {layer: sheep, id: 4, tension: 0.2, a: 4, b: 8, ink: 0.6,
     points: [[60, 330], [200, 290], [360, 340]], brush: {preset: sheep, wetness: 240, dry_out: 0}}
  - {layer: slanted, id: 5, technique: slanted, tension: 0.2, a: 4, b: 9,
     points: [[420, 330], [540, 290], [700, 350]],
     brush: {preset: sheep, wetness: 230, dry_out: 0}}
)";

StrokeSheet load(const std::string& paper, bool diffuse) {
  char text[4096];
  std::snprintf(text, sizeof text, kStrokes, paper.c_str());
  std::string yaml = text;
  if (!diffuse) yaml += "diffusion: {enabled: false}\n";
  // Named after the process and the test: test runs may go side by side.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path file =
      fs::temp_directory_path() / ("tsun_wet_stroke_" + std::to_string(::getpid()) + "_" + test +
                                   "_" + paper + (diffuse ? "_on" : "_off") + ".yaml");
  std::ofstream(file) << yaml;
  StrokeSheet sheet = load_strokes_file(file.string());
  fs::remove(file);
  return sheet;
}

Canvas paint(const StrokeSheet& s) {
  const PaperSheet sheet = make_sheet(s.paper, s.width, s.height);
  return lay_ink(s.strokes, s.seed, s.layers, s.width, s.height, s.paper, sheet).canvas;
}

struct Inside {
  size_t pixels = 0;
  double median = 0;
  double pale = 0;  // share of the pixels below a third of the median
};

// The papels at least `margin` px (Euclidean) inside the brush's footprint (ink laid > 0.02).
Inside measure(const Grid<float>& brush, const Grid<float>& diffused, int margin = 2) {
  const int W = brush.width(), H = brush.height();
  std::vector<float> ink;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool inside = true;
      for (int dy = -margin; dy <= margin && inside; ++dy)
        for (int dx = -margin; dx <= margin && inside; ++dx) {
          if (dx * dx + dy * dy > margin * margin) continue;
          const int nx = x + dx, ny = y + dy;
          inside = nx >= 0 && ny >= 0 && nx < W && ny < H && brush.at(nx, ny) > 0.02f;
        }
      if (inside) ink.push_back(diffused.at(x, y));
    }
  Inside out;
  out.pixels = ink.size();
  if (ink.empty()) return out;
  std::vector<float> sorted = ink;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  out.median = sorted[sorted.size() / 2];
  size_t pale = 0;
  for (float v : ink) pale += v < out.median / 3;
  out.pale = double(pale) / double(ink.size());
  return out;
}

TEST(WetStroke, HsuanKeepsContinuousInkInsideWetStrokes) {
  const StrokeSheet dry = load("hsuan", false), wet = load("hsuan", true);
  const Canvas brush = paint(dry), diffused = paint(wet);
  for (size_t l = 0; l < wet.layers.size(); ++l) {
    const Inside in = measure(brush.layer(int(l)), diffused.layer(int(l)));
    std::printf("hsuan %-8s inside %6zu px, median ink %.3f, below a third of it %.2f%%\n",
                wet.layers[l].c_str(), in.pixels, in.median, 100 * in.pale);
    EXPECT_GT(in.pixels, 500u) << wet.layers[l];
    EXPECT_GT(in.median, 0.05) << wet.layers[l];
    EXPECT_LE(in.pale, 0.03) << wet.layers[l] << ": white lines inside the stroke";
  }
}

// The fibres show at the edge instead: on Hsuan paper the ink runs past the brush's footprint
// and the diffused stroke's outline (holes filled) is longer than the footprint's, feathered;
// on silk and sized paper the outline stays as smooth as the brush left it.
struct Edge {
  double outside = 0;  // share of the ink beyond the brush's footprint
  double outline = 0;  // the diffused strokes' outlines over the footprints', mean over strokes
};

Edge edge(const char* paper) {
  const StrokeSheet dry = load(paper, false), wet = load(paper, true);
  const Canvas brush = paint(dry), diffused = paint(wet);
  double out = 0, total = 0, outline = 0;
  for (size_t l = 0; l < wet.layers.size(); ++l) {
    const Grid<float>& b = brush.layer(int(l));
    const Grid<float>& d = diffused.layer(int(l));
    for (size_t i = 0; i < d.size(); ++i) {
      total += d.data()[i];
      if (b.data()[i] <= 0.02f) out += d.data()[i];
    }
    outline += measure_blot(d, 0.05f).outline / measure_blot(b, 0.02f).outline;
  }
  return {out / total, outline / double(wet.layers.size())};
}

TEST(WetStroke, HsuanFeathersPastTheEdgeMoreThanSilkAndSizedPaper) {
  const Edge hsuan = edge("hsuan"), silk = edge("silk"), sized = edge("sized");
  std::printf("ink outside the brush's footprint: hsuan %.3f, silk %.3f, sized %.3f\n",
              hsuan.outside, silk.outside, sized.outside);
  std::printf("outline over the footprint's: hsuan %.3f, silk %.3f, sized %.3f\n", hsuan.outline,
              silk.outline, sized.outline);
  // 7% at the default 40 steps (13% at 150, which ran strokes into grey clouds on real frames):
  // a feathered edge, not a wash.
  EXPECT_GT(hsuan.outside, 0.05);
  EXPECT_GT(hsuan.outside, 2 * sized.outside);
  EXPECT_GT(hsuan.outline, 1.02);
  EXPECT_GT(hsuan.outline, silk.outline + 0.02);
  EXPECT_GT(hsuan.outline, sized.outline + 0.02);
}

}  // namespace
}  // namespace tsun
