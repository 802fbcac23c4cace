// The Cryptomatte coverages of a painting (tsun/render/mattes.h): a style's matte times ink.Y
// is its layer; a stroke's is its ink within the attribution's error, measured here against the
// stroke diffused on a layer of its own.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "tsun/brush/strokes_file.h"
#include "tsun/render/ink.h"
#include "tsun/render/mattes.h"

namespace fs = std::filesystem;

namespace tsun {
namespace {

// Strokes that cross and lie side by side on Hsuan paper, in two layers, wet enough to spread.
const char* kStrokes = R"(
paper: {width: 320, height: 200, preset: hsuan}
seed: 5
layers: [lines, wash]
brush: {preset: mixed, dry_out: 0, wetness: 200}
strokes:
  - {layer: lines, id: 11, tension: 0.2, a: 3, b: 5, points: [[20, 40], [150, 60], [300, 50]]}
  - {layer: lines, id: 12, tension: 0.2, a: 3, b: 5, points: [[20, 58], [150, 78], [300, 68]]}
  - {layer: lines, id: 13, tension: 0.2, a: 3, b: 6, points: [[160, 10], [170, 100], [150, 190]]}
  - {layer: wash, id: 21, tension: 0.2, a: 8, b: 16, ink: 0.5,
     points: [[30, 150], [160, 120], [290, 160]]}
)";

StrokeSheet load() {
  const fs::path file =
      fs::temp_directory_path() / ("tsun_mattes_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << kStrokes;
  StrokeSheet sheet = load_strokes_file(file.string());
  fs::remove(file);
  return sheet;
}

// A name's coverage at each pixel, read back from the channels as a compositor would: the sum of
// the coverages whose id is the name's.
Grid<float> coverage_of(const MatteImage& m, const std::string& name) {
  const float id = cryptomatte_id(name);
  Grid<float> out(m.width(), m.height(), 0.0f);
  const size_t nc = m.channel_names().size();
  std::vector<float> pixels(out.size() * nc);
  m.fill(0, m.height(), pixels.data(), nc);
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t c = 0; c + 1 < nc; c += 2)
      if (pixels[i * nc + c] == id) out.data()[i] += pixels[i * nc + c + 1];
  return out;
}

TEST(Mattes, AStylesMatteTimesInkIsItsLayer) {
  StrokeSheet s = load();
  const PaperSheet sheet = make_sheet(s.paper, s.width, s.height);
  InkResult r = lay_ink(s.strokes, s.seed, s.layers, s.width, s.height, s.paper, sheet);
  const Grid<float> ink = r.canvas.total_ink();
  const std::vector<MatteImage> m = frame_mattes({"style"}, r.canvas, ink, s.strokes, nullptr);
  ASSERT_EQ(m.size(), 1u);
  for (size_t l = 0; l < s.layers.size(); ++l) {
    const Grid<float> c = coverage_of(m[0], s.layers[l]);
    double worst = 0, total = 0;
    for (size_t i = 0; i < ink.size(); ++i) {
      worst = std::max(
          worst, std::abs(double(c.data()[i]) * ink.data()[i] - r.canvas.layer(int(l)).data()[i]));
      total += r.canvas.layer(int(l)).data()[i];
    }
    EXPECT_GT(total, 100) << s.layers[l];
    EXPECT_LT(worst, 1e-5) << s.layers[l];
  }
}

TEST(Mattes, AStrokesMatteTimesInkIsItsDiffusedInkWithinTheStatedError) {
  StrokeSheet s = load();
  const PaperSheet sheet = make_sheet(s.paper, s.width, s.height);
  InkResult r = lay_ink(s.strokes, s.seed, s.layers, s.width, s.height, s.paper, sheet, true);
  const Grid<float> ink = r.canvas.total_ink();
  const std::vector<MatteImage> m = frame_mattes({"stroke"}, r.canvas, ink, s.strokes, &r.shares);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].names().size(), s.strokes.size());
  // Within a layer, the strokes' coverages add up to the layer's share wherever it has ink.
  for (size_t l = 0; l < s.layers.size(); ++l) {
    Grid<float> sum(s.width, s.height, 0.0f);
    for (const Stroke& st : s.strokes)
      if (st.layer == int(l)) {
        const Grid<float> c = coverage_of(m[0], stroke_matte_name(s.layers[l], st.id));
        for (size_t i = 0; i < sum.size(); ++i) sum.data()[i] += c.data()[i];
      }
    double worst = 0;
    for (size_t i = 0; i < ink.size(); ++i)
      if (ink.data()[i] > 0)
        worst = std::max(worst, std::abs(double(sum.data()[i]) -
                                         r.canvas.layer(int(l)).data()[i] / ink.data()[i]));
    EXPECT_LT(worst, 1e-4) << s.layers[l];
  }
  // Each stroke of the crossing lines against itself diffused on a layer of its own (the
  // others unchanged): the attributed ink's error, summed over the frame, relative to its ink.
  for (size_t k = 0; k < 3; ++k) {
    std::vector<Stroke> apart = s.strokes;
    apart[k].layer = int(s.layers.size());
    std::vector<std::string> layers = s.layers;
    layers.push_back("apart");
    const InkResult truth = lay_ink(apart, s.seed, layers, s.width, s.height, s.paper, sheet);
    const Grid<float> c =
        coverage_of(m[0], stroke_matte_name(s.layers[size_t(s.strokes[k].layer)], s.strokes[k].id));
    const Grid<float>& own = truth.canvas.layer(int(s.layers.size()));
    double error = 0, total = 0;
    for (size_t i = 0; i < ink.size(); ++i) {
      error += std::abs(double(c.data()[i]) * ink.data()[i] - own.data()[i]);
      total += own.data()[i];
    }
    ASSERT_GT(total, 100);
    RecordProperty("stroke_" + std::to_string(k) + "_error", std::to_string(error / total));
    std::printf("stroke %zu: attributed ink off by %.4f of its ink\n", k, error / total);
    EXPECT_LT(error / total, 0.06) << "stroke " << k;  // measured 0.014-0.036
  }
}

// Deposits laid by hand on two tiles: a papel nine strokes laid on keeps the six that laid most
// as the order lets slots tell (a later, larger one takes the least one's slot); a stroke laying
// twice on a papel adds up in its slot; a run without deposits of its own (a stroke that crossed
// the tile without touching it) and a deposit without carbon give no share.
TEST(Mattes, DepositSharesKeepTheStrokesThatLaidMostOnEachPapelAndWhoLaidIt) {
  constexpr int W = 70, H = 3;  // two tiles side by side
  TiledDeposits d(W, H);
  d.sources.resize(d.tiles.size());
  auto lay = [&](uint32_t stroke, int x, int y, float carbon) {
    const uint32_t papel = uint32_t(y * W + x);
    const size_t t = d.tile_of(papel);
    std::vector<TiledDeposits::SourceRun>& runs = d.sources[t];
    if (runs.empty() || runs.back().stroke != stroke)
      runs.push_back({uint32_t(d.tiles[t].size()), stroke});
    d.add({papel, 0, 0, 1.0f, carbon * 0.75f, carbon * 0.25f});
  };
  for (uint32_t s = 0; s < 8; ++s) lay(s, 5, 1, float(s + 1));  // strokes 0-7 lay 1-8
  lay(8, 5, 1, 0.5f);                                           // less than any kept: dropped
  lay(9, 6, 1, 2.0f);
  lay(9, 6, 1, 1.0f);  // the same stroke again: 3 in one slot
  d.sources[d.tile_of(66)].push_back({uint32_t(d.tiles[d.tile_of(66)].size()), 10});  // no deposit
  lay(11, 66, 2, 4.0f);
  lay(12, 67, 2, 0.0f);  // no carbon
  const DepositShares sh = deposit_shares(d);
  auto shares_at = [&](int x, int y) {
    const size_t p = size_t(y) * W + size_t(x);
    std::vector<std::pair<uint32_t, float>> out;
    for (size_t k = sh.first[p]; k < sh.first[p] + sh.count[p]; ++k)
      out.emplace_back(sh.shares.at(k).stroke, sh.shares.at(k).carbon);
    return out;
  };
  using V = std::vector<std::pair<uint32_t, float>>;
  // Strokes 0-5 fill the six slots; 6 (7) takes 0's (1), 7 (8) takes 1's (2).
  EXPECT_EQ(shares_at(5, 1), (V{{6, 7.0f}, {7, 8.0f}, {2, 3.0f}, {3, 4.0f}, {4, 5.0f}, {5, 6.0f}}));
  EXPECT_EQ(shares_at(6, 1), (V{{9, 3.0f}}));
  EXPECT_EQ(shares_at(66, 2), (V{{11, 4.0f}}));
  size_t counted = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      counted += sh.count[size_t(y) * W + size_t(x)];
      if (!((x == 5 || x == 6) && y == 1) && !(x == 66 && y == 2))
        EXPECT_TRUE(shares_at(x, y).empty()) << x << "," << y;
    }
  EXPECT_EQ(counted, sh.shares.size());  // every share is some papel's, once
}

}  // namespace
}  // namespace tsun
