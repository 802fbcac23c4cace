// Ink diffusion (thesis chapter 4), checked by properties: conservation, determinism, spread,
// the papers' characters, the filter effect, wet-in-wet.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "tsun/core/presets.h"
#include "tsun/paper/blot.h"
#include "tsun/paper/diffusion.h"
#include "tsun/paper/paper_params.h"
#include "tsun/paper/paper_sheet.h"

namespace tsun {
namespace {

PaperParams preset(const std::string& name) {
  return paper_params_from(find_preset(paper_presets(), name, ".", {}).params);
}

// A drop of ink: a disc of water and carbon at the sheet's centre, laid at step `step`.
std::vector<InkDeposit> drop(int n, double radius, float water, float carbon, float coarse,
                             uint32_t step = 0, uint32_t layer = 0, double cx = -1,
                             double cy = -1) {
  if (cx < 0) cx = n / 2.0, cy = n / 2.0;
  std::vector<InkDeposit> out;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const float cover = float(std::clamp(radius + 0.5 - d, 0.0, 1.0));
      if (cover > 0)
        out.push_back({uint32_t(y * n + x), step, layer, water * cover,
                       carbon * cover * (1 - coarse), carbon * cover * coarse});
    }
  return out;
}

struct Diffused {
  Canvas canvas;
  DiffusionStats stats;
};

Diffused run(const PaperParams& p, DiffusionSettings s, const std::vector<InkDeposit>& deposits,
             int n = 160, int layers = 1) {
  PaperSheet sheet = make_paper(p, n, n, 7);
  std::vector<std::string> names;
  for (int l = 0; l < layers; ++l) names.push_back("l" + std::to_string(l));
  Diffused r{Canvas(n, n, names), {}};
  r.stats = diffuse(sheet, p, s, deposits, r.canvas);
  return r;
}

DiffusionSettings steps(int n, float humidity = 0.5f) {
  DiffusionSettings s;
  s.max_steps = n, s.humidity = humidity, s.stop_water = 0;
  return s;
}

TEST(Diffusion, CarbonIsConservedAndWaterIsAccountedFor) {
  for (const char* paper : {"hsuan", "silk", "sized"}) {
    Diffused r = run(preset(paper), steps(120), drop(160, 10, 3, 1.5f, 0.3f));
    EXPECT_GT(r.stats.carbon_in, 100);
    EXPECT_LT(std::abs(r.stats.carbon_out - r.stats.carbon_in) / r.stats.carbon_in, 1e-4) << paper;
    double ink = 0;
    for (size_t i = 0; i < r.canvas.layer(0).size(); ++i) ink += r.canvas.layer(0).data()[i];
    EXPECT_LT(std::abs(ink - r.stats.carbon_in) / r.stats.carbon_in, 1e-4) << paper;  // capacity 1
    EXPECT_LT(std::abs(r.stats.water_left + r.stats.water_evaporated - r.stats.water_in) /
                  r.stats.water_in,
              1e-4)
        << paper;
  }
}

// Ink in each corner of the sheet: the tiles at the paper's edges read their border's
// neighbours (the top-left one read the papel before the grid; ASan's make test-sanitize
// reported it), and nothing leaves the paper.
TEST(Diffusion, InkInTheCornersStaysOnThePaper) {
  const int n = 100;
  const double corners[4][2] = {{0.5, 0.5}, {n - 0.5, 0.5}, {0.5, n - 0.5}, {n - 0.5, n - 0.5}};
  for (const auto& c : corners) {
    Diffused r = run(preset("hsuan"), steps(30), drop(n, 6, 3, 1.5f, 0.3f, 0, 0, c[0], c[1]), n);
    EXPECT_GT(r.stats.carbon_in, 10);
    EXPECT_LT(std::abs(r.stats.carbon_out - r.stats.carbon_in) / r.stats.carbon_in, 1e-4)
        << c[0] << ", " << c[1];
  }
}

TEST(Diffusion, SamePixelsForOneAndTwoThreads) {
  auto once = [&](int threads) {
    Diffused* out = nullptr;
    tbb::task_arena(threads).execute(
        [&] { out = new Diffused(run(preset("hsuan"), steps(60), drop(160, 12, 3, 1, 0.5f))); });
    Diffused r = std::move(*out);
    delete out;
    return r;
  };
  Diffused a = once(1), b = once(2);
  EXPECT_EQ(
      std::memcmp(a.canvas.layer(0).data(), b.canvas.layer(0).data(), a.canvas.layer(0).size() * 4),
      0);
  EXPECT_EQ(
      std::memcmp(a.canvas.water().data(), b.canvas.water().data(), a.canvas.water().size() * 4),
      0);
}

// Two layers: a dense drop and a dilute one laid later beside it, then `more`.
std::vector<InkDeposit> two_layers(int n, const std::vector<InkDeposit>& more) {
  std::vector<InkDeposit> deposits = drop(n, 9, 3, 1.5f, 0.3f, 0, 0, 60, 60);
  for (const InkDeposit& d : drop(n, 14, 0.6f, 0.2f, 0.5f, 25, 1, 120, 110)) deposits.push_back(d);
  deposits.insert(deposits.end(), more.begin(), more.end());
  return deposits;
}

// Two diffusions of two layers that took the same steps and gave the same bits.
void expect_same_bits(const Diffused& a, const Diffused& b, const std::string& paper) {
  EXPECT_EQ(a.stats.steps, b.stats.steps) << paper;
  EXPECT_EQ(a.stats.water_evaporated, b.stats.water_evaporated) << paper;
  for (int l = 0; l < 2; ++l)
    EXPECT_EQ(std::memcmp(a.canvas.layer(l).data(), b.canvas.layer(l).data(),
                          a.canvas.layer(l).size() * 4),
              0)
        << paper << " layer " << l;
  EXPECT_EQ(
      std::memcmp(a.canvas.water().data(), b.canvas.water().data(), a.canvas.water().size() * 4), 0)
      << paper;
}

// The shortcut for tiles with no free water (they only evaporate, and their carbon is not
// copied again while both buffers agree) gives the same bits as working out their flows: two
// layers, a dense drop and a dilute one laid later beside it (ink laid and refilled on tiles
// that had been still), on each paper.
TEST(Diffusion, StillTilesGiveTheSameBitsAsTheirFullStep) {
  const int n = 192;
  const std::vector<InkDeposit> deposits =
      two_layers(n, drop(n, 4, 0.2f, 0.4f, 0.0f, 50, 0, 62, 64));
  for (const char* paper : {"hsuan", "silk", "sized"}) {
    DiffusionSettings fast = steps(90, 0.6f), full = fast;
    full.still_tiles = false;
    const Diffused a = run(preset(paper), fast, deposits, n, 2);
    const Diffused b = run(preset(paper), full, deposits, n, 2);
    expect_same_bits(a, b, paper);
  }
}

// The same drops as above, with a tile row 32 papels wide gathered eight papels at once (its
// sums in registers) and one papel at a time: the same bits. The 200-papel sheet has a column of
// tiles 8 wide, which take the one-at-a-time loop either way.
TEST(Diffusion, WholeTileRowsGiveTheSameBitsAsOnePapelAtATime) {
  const int n = 200;
  const std::vector<InkDeposit> deposits =
      two_layers(n, drop(n, 6, 2, 0.8f, 0.4f, 10, 0, 195, 100));
  for (const char* paper : {"hsuan", "silk", "sized"}) {
    DiffusionSettings lanes = steps(90, 0.6f), single = lanes;
    single.whole_rows = false;
    const Diffused a = run(preset(paper), lanes, deposits, n, 2);
    const Diffused b = run(preset(paper), single, deposits, n, 2);
    expect_same_bits(a, b, paper);
  }
}

// Planes made ahead are zeros, given only for their own sheet size and only as many as were
// made, and a diffusion that takes them gives the same bits as one on fresh planes.
TEST(Diffusion, PlanesMadeAheadAreZerosAndGiveTheSamePixels) {
  const int n = 160;
  const size_t papels = PaperSheet::grid_size_for(n, n);
  {
    PlanesAhead ahead(n, n, 2);
    EXPECT_TRUE(ahead.take(PaperSheet::grid_size_for(n, n + 1)).empty());
    for (int i = 0; i < 2; ++i) {
      const ZeroPagesVector<float> p = ahead.take(papels);
      ASSERT_EQ(p.size(), papels);
      EXPECT_EQ(std::count(p.begin(), p.end(), 0.0f), std::ptrdiff_t(papels));
    }
    EXPECT_TRUE(ahead.take(papels).empty());  // no more than were made
  }
  const PaperParams p = preset("hsuan");
  const PaperSheet sheet = make_paper(p, n, n, 7);
  ASSERT_EQ(sheet.grid_size(), papels);
  const std::vector<InkDeposit> deposits = drop(n, 12, 3, 1, 0.5f);
  Canvas fresh(n, n, {"l0", "l1"}), taken(n, n, {"l0", "l1"});
  const DiffusionStats a = diffuse(sheet, p, steps(60), deposits, fresh);
  // Fewer planes than the diffusion uses, so it takes some and makes the rest.
  PlanesAhead ahead(n, n, planes_diffused(2) - 3);
  const DiffusionStats b = diffuse(sheet, p, steps(60), deposits, taken, &ahead);
  EXPECT_EQ(a.water_evaporated, b.water_evaporated);
  EXPECT_EQ(std::memcmp(fresh.layer(0).data(), taken.layer(0).data(), fresh.layer(0).size() * 4),
            0);
  EXPECT_EQ(std::memcmp(fresh.water().data(), taken.water().data(), fresh.water().size() * 4), 0);
  EXPECT_TRUE(ahead.take(papels).empty());  // what was left is freed
}

TEST(Diffusion, SpreadGrowsWithStepsAndHumidity) {
  const PaperParams hsuan = preset("hsuan");
  double last = 0;
  for (int n : {5, 20, 60}) {
    Diffused r = run(hsuan, steps(n), drop(160, 8, 3, 1.5f, 0));
    const double radius = measure_blot(r.canvas.water(), 1e-4f).radius;
    EXPECT_GT(radius, last) << n << " steps";
    last = radius;
  }
  const double dry =
      measure_blot(run(hsuan, steps(150, 0.1f), drop(160, 8, 3, 1.5f, 0)).canvas.layer(0), 0.02f)
          .radius;
  const double humid =
      measure_blot(run(hsuan, steps(150, 0.9f), drop(160, 8, 3, 1.5f, 0)).canvas.layer(0), 0.02f)
          .radius;
  EXPECT_GT(humid, dry + 0.5);
}

TEST(Diffusion, SilkSpreadsAlongItsWeaveAndHsuanEdgesAreRough) {
  // The blot where its ink is at least 0.1.
  auto blot = [&](const char* paper) {
    return measure_blot(run(preset(paper), steps(150), drop(160, 8, 3, 1.5f, 0)).canvas.layer(0),
                        0.1f);
  };
  const Blot silk = blot("silk"), hsuan = blot("hsuan"), sized = blot("sized");
  EXPECT_GT(silk.aspect, 1.2);     // wider than tall: the weft pulls harder
  EXPECT_LT(silk.roughness, 1.1);  // and smooth
  EXPECT_LT(hsuan.aspect, silk.aspect);
  // Hsuan's fibres feather its edge, more than silk's or sized paper's; they do not break the
  // blot inside (white fibre lines through it once were most of its "roughness").
  EXPECT_GT(hsuan.outline_roughness, silk.outline_roughness + 0.03);
  EXPECT_GT(hsuan.outline_roughness, sized.outline_roughness + 0.03);
  EXPECT_LE(hsuan.holes, 0.01 * hsuan.area);
}

TEST(Diffusion, MoreAbsorbentPapelsHoldMoreWater) {
  // Eq. 4.1: Absorbency(p) ~ N ~ Q, the water a papel keeps from the ink passing through it
  // grows with its absorbency (its fibres), on every paper; and no papel passes on more than
  // its free water (K at most 1, eq. 4.2).
  for (const char* name : {"hsuan", "silk", "sized"}) {
    const PaperParams p = preset(name);
    const PaperSheet sheet = make_paper(p, 96, 96, 7);
    double covariance = 0, mean_a = 0, mean_h = 0;
    const int n = 96 * 96;
    int off = 0, too_fast = 0;  // papels not holding retention x absorbency; K above 1
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) {
        const float a = sheet.absorbency[sheet.index(x, y)];
        mean_a += a / n, mean_h += water_held(p, a) / n;
      }
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x) {
        const float a = sheet.absorbency[sheet.index(x, y)];
        covariance += (a - mean_a) * (water_held(p, a) - mean_h) / n;
        off += std::abs(water_held(p, a) - p.retention * a) > 1e-6f;
        too_fast += !(out_rate(p, a) <= 1.0f && out_rate(p, a) >= 0.0f);
      }
    EXPECT_EQ(off, 0) << name;
    EXPECT_EQ(too_fast, 0) << name;
    EXPECT_GT(covariance, 0) << name;
  }
}

TEST(Diffusion, HsuanFibresKeepTheirInkAsAWetSheetDries) {
  // A square of paper soaked evenly with ink, left to dry. The fibres (the most absorbent
  // papels) hold the most water, so as the paper dries they keep their ink; they do not drain
  // into the paper between them and show as white lines.
  const int n = 128;
  std::vector<InkDeposit> wet;
  for (int y = 24; y < 104; ++y)
    for (int x = 24; x < 104; ++x) wet.push_back({uint32_t(y * n + x), 0, 0, 1.0f, 0.45f, 0.05f});
  const PaperParams hsuan = preset("hsuan");
  const PaperSheet sheet = make_paper(hsuan, n, n, 7);
  Canvas canvas(n, n, {"l0"});
  DiffusionSettings s;  // the default steps and humidity
  diffuse(sheet, hsuan, s, wet, canvas);
  double fibre = 0, paper = 0;
  int fibres = 0, papels = 0;
  std::vector<float> inside;
  for (int y = 30; y < 98; ++y)
    for (int x = 30; x < 98; ++x) {
      const float ink = canvas.layer(0).at(x, y);
      inside.push_back(ink);
      if (sheet.absorbency[sheet.index(x, y)] > hsuan.absorbency_base + hsuan.absorbency_var)
        fibre += ink, ++fibres;
      else
        paper += ink, ++papels;
    }
  ASSERT_GT(fibres, 200);
  ASSERT_GT(papels, 200);
  std::nth_element(inside.begin(), inside.begin() + inside.size() / 2, inside.end());
  const float median = inside[inside.size() / 2];
  const double pale =
      double(std::count_if(inside.begin(), inside.end(), [&](float v) { return v < median / 3; })) /
      double(inside.size());
  const double ratio = (fibre / fibres) / (paper / papels);
  std::printf("fibres' ink over the paper's %.3f; below a third of the median %.2f%%\n", ratio,
              100 * pale);
  EXPECT_GT(ratio, 0.9);  // the fibres as dark as the paper around them, or darker
  EXPECT_LT(ratio, 1.6);  // but not a dark web either
  EXPECT_LT(pale, 0.01);
}

TEST(Diffusion, CoarseInkLeavesADarkerRimWhereItWasLaid) {
  // The filter effect (4.2.2): coarse particles stay where the holes are too small or the
  // flow too slow, so more of the carbon stays inside the drop's own disc, and its edge there
  // is darker than fine ink's.
  const PaperParams hsuan = preset("hsuan");
  auto inside = [&](float coarse, double from, double to) {
    Diffused r = run(hsuan, steps(150), drop(160, 12, 3, 1.5f, coarse));
    double sum = 0;
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 160; ++x) {
        const double d = std::hypot(x + 0.5 - 80, y + 0.5 - 80);
        if (d >= from && d < to) sum += r.canvas.layer(0).at(x, y);
      }
    return sum;
  };
  EXPECT_GT(inside(0.8f, 0, 12), inside(0, 0, 12) * 1.1);  // more stays in the drop
  EXPECT_GT(inside(0.8f, 9, 12), inside(0, 9, 12) * 1.1);  // its rim darker
  EXPECT_LT(inside(0.8f, 14, 40), inside(0, 14, 40));      // less runs beyond it
}

// Two strokes (discs here) side by side: a dilute wet one, then a dense dry one overlapping it.
double dense_ink_beyond_its_area(int dense_start) {
  const int n = 160;
  std::vector<InkDeposit> d = drop(n, 20, 2.5f, 0.15f, 0, 0, 0, 65, 80);  // dilute
  std::vector<InkDeposit> dense = drop(n, 8, 0.2f, 1.2f, 0, uint32_t(dense_start), 1, 85, 80);
  d.insert(d.end(), dense.begin(), dense.end());
  Diffused r = run(preset("hsuan"), steps(400), d, n, 2);
  double beyond = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      if (std::hypot(x + 0.5 - 85, y + 0.5 - 80) > 11) beyond += r.canvas.layer(1).at(x, y);
  return beyond;
}

TEST(Diffusion, DenseInkFollowingDiluteMergesIntoItWhileWet) {
  // 4.5, Fig 4.7: laid into the dilute stroke while wet, the dense ink runs out into it; laid
  // after the dilute one has dried, it stays close to where it was put.
  const double wet = dense_ink_beyond_its_area(2), dry = dense_ink_beyond_its_area(300);
  EXPECT_GT(wet, 3 * dry);
  EXPECT_GT(wet, 5.0);
}

TEST(Diffusion, SegmentsArriveInOrderAlongTheStroke) {
  // Stroke segmentation (Fig 4.5): deposits at later steps land later, so with the same ink
  // an early segment has spread further than a late one.
  const int n = 160;
  std::vector<InkDeposit> d = drop(n, 6, 2, 1, 0, 0, 0, 50, 80);
  std::vector<InkDeposit> late = drop(n, 6, 2, 1, 0, 60, 0, 110, 80);
  d.insert(d.end(), late.begin(), late.end());
  Diffused r = run(preset("hsuan"), steps(80), d, n);
  double early_spread = 0, late_spread = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const float v = r.canvas.layer(0).at(x, y);
      if (std::hypot(x + 0.5 - 50, y + 0.5 - 80) > 8 && x < 80) early_spread += v;
      if (std::hypot(x + 0.5 - 110, y + 0.5 - 80) > 8 && x >= 80) late_spread += v;
    }
  EXPECT_GT(early_spread, late_spread * 1.5);
}

// A half-size frame's paper (issue 19): papels twice as wide, each step four of a 1080-line
// frame's (diffusion_time_step), so a quarter of the steps. A drop of the same ink per papel
// spreads as far in the picture and dries as much as on the full sheet, and nothing is lost.
TEST(Diffusion, AHalfSizeSheetTakesLongerStepsAndSpreadsAsFarInThePicture) {
  const PaperParams hsuan = preset("hsuan");
  ASSERT_EQ(diffusion_time_step(1), 1);
  ASSERT_EQ(diffusion_time_step(2), 1);
  ASSERT_EQ(diffusion_time_step(0.5), 4);
  ASSERT_EQ(diffusion_time_step(0.25), kMaxDiffusionTimeStep);
  const Diffused full = run(hsuan, steps(60), drop(160, 8, 3, 1.5f, 0), 160);
  DiffusionSettings coarse = steps(60);
  coarse.time_step = diffusion_time_step(0.5);
  const Diffused half = run(paper_at_scale(hsuan, 0.5), coarse, drop(80, 4, 3, 1.5f, 0), 80);
  EXPECT_EQ(half.stats.steps, 15);
  EXPECT_LT(std::abs(half.stats.carbon_out - half.stats.carbon_in) / half.stats.carbon_in, 1e-4);
  const double r_full = measure_blot(full.canvas.layer(0), 0.02f).radius;
  const double r_half = 2 * measure_blot(half.canvas.layer(0), 0.02f).radius;
  EXPECT_GT(r_full, 10);  // it spread beyond the 8 papels it was laid on
  EXPECT_NEAR(r_half, r_full, 0.1 * r_full);
  const double dried_full = full.stats.water_evaporated / full.stats.water_in;
  const double dried_half = half.stats.water_evaporated / half.stats.water_in;
  EXPECT_NEAR(dried_half, dried_full, 0.1 * dried_full);
  std::printf("blot radius %.2f papels at full size, %.2f at half size (x2); dried %.3f, %.3f\n",
              r_full, r_half, dried_full, dried_half);
  // The full sheet is still spreading after a quarter of the steps: the match above is not
  // that of two blots that had both stopped.
  const Diffused hurried = run(hsuan, steps(15), drop(160, 8, 3, 1.5f, 0), 160);
  EXPECT_LT(measure_blot(hurried.canvas.layer(0), 0.02f).radius, r_full - 1);
}

}  // namespace
}  // namespace tsun
