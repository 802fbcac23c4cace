// The paper sheet on disk (paper_cache.h): what is read back is the sheet made, to the bit; a
// damaged, truncated or foreign file is never used; the key follows what the sheet is made of.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "log_lines.h"
#include "test_files.h"
#include "tsun/paper/paper_cache.h"

namespace tsun {
namespace {
namespace fs = std::filesystem;

std::vector<const ZeroPagesVector<float>*> planes(const PaperSheet& s) {
  std::vector<const ZeroPagesVector<float>*> all{&s.absorbency, &s.hole};
  for (const auto& p : s.pull) all.push_back(&p);
  return all;
}

void expect_same_sheet(const PaperSheet& a, const PaperSheet& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.stride, b.stride);
  const auto pa = planes(a), pb = planes(b);
  for (size_t k = 0; k < pa.size(); ++k) {
    ASSERT_EQ(pa[k]->size(), pb[k]->size());
    EXPECT_EQ(std::memcmp(pa[k]->data(), pb[k]->data(), pa[k]->size() * sizeof(float)), 0)
        << "plane " << k;
  }
}

TEST(PaperCache, ReadsBackTheSheetItMadeToTheBit) {
  const fs::path dir = testing::temp_folder();
  PaperParams p;
  const int W = 131, H = 77;  // not a whole number of tiles or lanes
  const PaperSheet made = make_paper(p, W, H, 11);
  testing::LogLines said;
  const PaperSheet first = cached_paper(p, W, H, 11, dir.string(), said.log());
  expect_same_sheet(first, made);
  ASSERT_EQ(said.info.size(), 1u);
  EXPECT_NE(said.info[0].find("making the paper sheet"), std::string::npos) << said.info[0];
  const std::string path = paper_cache_path(dir.string(), paper_cache_key(p, W, H, 11));
  ASSERT_TRUE(fs::exists(path));
  const PaperSheet second = cached_paper(p, W, H, 11, dir.string(), said.log());
  expect_same_sheet(second, made);
  ASSERT_EQ(said.info.size(), 2u);
  EXPECT_NE(said.info[1].find("paper sheet from"), std::string::npos) << said.info[1];
  EXPECT_TRUE(said.warnings.empty());
}

TEST(PaperCache, ADamagedOrTruncatedFileIsNeverUsed) {
  const fs::path dir = testing::temp_folder();
  PaperParams p;
  const int W = 64, H = 48;
  const uint64_t key = paper_cache_key(p, W, H, 3);
  const std::string path = paper_cache_path(dir.string(), key);
  const PaperSheet made = make_paper(p, W, H, 3);
  fs::create_directories(dir);
  write_paper_cache(path, key, made);
  ASSERT_EQ(read_paper_cache(path, key, W, H).state, CacheState::Valid);
  const auto size = fs::file_size(path);
  testing::flip_bits(path, std::streamoff(size - 100), 0x10);  // one bit of the last plane
  PaperCacheRead r = read_paper_cache(path, key, W, H);
  EXPECT_EQ(r.state, CacheState::Corrupt);
  EXPECT_NE(r.why.find("checksum"), std::string::npos) << r.why;
  // cached_paper says so, makes the sheet again and mends the file.
  testing::LogLines said;
  expect_same_sheet(cached_paper(p, W, H, 3, dir.string(), said.log()), made);
  ASSERT_EQ(said.warnings.size(), 1u);
  EXPECT_NE(said.warnings[0].find("corrupt"), std::string::npos) << said.warnings[0];
  EXPECT_EQ(read_paper_cache(path, key, W, H).state, CacheState::Valid);
  fs::resize_file(path, size - 4);
  r = read_paper_cache(path, key, W, H);
  EXPECT_EQ(r.state, CacheState::Corrupt);
  EXPECT_NE(r.why.find("bytes"), std::string::npos) << r.why;
  // A file made for another size, or another paper, under this key's name.
  write_paper_cache(path, key, make_paper(p, W + 1, H, 3));
  EXPECT_EQ(read_paper_cache(path, key, W, H).state, CacheState::Corrupt);
  write_paper_cache(path, key + 1, made);
  EXPECT_EQ(read_paper_cache(path, key, W, H).state, CacheState::Stale);
  std::ofstream(path, std::ios::binary) << "not a paper cache at all, just some text";
  EXPECT_EQ(read_paper_cache(path, key, W, H).state, CacheState::Corrupt);
  EXPECT_EQ(read_paper_cache((dir / "none.tpaper").string(), key, W, H).state, CacheState::Missing);
}

TEST(PaperCache, TheKeyFollowsWhatTheSheetIsMadeOf) {
  const PaperParams base;
  const uint64_t key = paper_cache_key(base, 200, 100, 5);
  EXPECT_EQ(paper_cache_key(base, 200, 100, 5), key);
  EXPECT_NE(paper_cache_key(base, 201, 100, 5), key);
  EXPECT_NE(paper_cache_key(base, 200, 101, 5), key);
  EXPECT_NE(paper_cache_key(base, 200, 100, 6), key);
  // Every parameter make_paper reads.
  std::vector<float PaperParams::*> read = {
      &PaperParams::absorbency_base,   &PaperParams::absorbency_var, &PaperParams::grain,
      &PaperParams::fibre_strength,    &PaperParams::fibre_length,   &PaperParams::fibre_density,
      &PaperParams::fibre_absorbency,  &PaperParams::hole_base,      &PaperParams::hole_var,
      &PaperParams::absorbency_weight, &PaperParams::texture_weight};
  for (auto field : read) {
    PaperParams p = base;
    p.*field *= 1.25f;
    EXPECT_NE(paper_cache_key(p, 200, 100, 5), key);
  }
  PaperParams woven = base;
  woven.fibres = FibreLayout::Woven;
  EXPECT_NE(paper_cache_key(woven, 200, 100, 5), key);
  for (auto field : {&PaperParams::weave_period, &PaperParams::weave_aspect}) {
    PaperParams p = woven;
    p.*field *= 1.25f;
    EXPECT_NE(paper_cache_key(p, 200, 100, 5), paper_cache_key(woven, 200, 100, 5));
  }
  // The flow's parameters and the colour are not the sheet's: one file serves them all.
  PaperParams flow = base;
  flow.flow_base *= 2, flow.evaporation *= 2, flow.refill *= 0.5f, flow.color = {0.5, 0.5, 0.5};
  EXPECT_EQ(paper_cache_key(flow, 200, 100, 5), key);
}

TEST(PaperCache, AFolderThatCannotBeWrittenCostsTimeNotTheSheet) {
  const fs::path dir = testing::temp_folder();
  fs::create_directories(dir);
  std::ofstream(dir / "a-file") << "x";
  // A folder under a file cannot be made, even by root.
  const std::string folder = (dir / "a-file" / "cache").string();
  PaperParams p;
  testing::LogLines said;
  expect_same_sheet(cached_paper(p, 40, 30, 1, folder, said.log()), make_paper(p, 40, 30, 1));
  ASSERT_EQ(said.warnings.size(), 1u);
  EXPECT_NE(said.warnings[0].find("made for this process only"), std::string::npos)
      << said.warnings[0];
}

TEST(ShotCache, TheFolderIsTheSurfaceCachesUnlessToldOtherwise) {
  const char* saved = std::getenv("TSUN_SHOT_CACHE_DIR");
  const std::string keep = saved ? saved : "";
  unsetenv("TSUN_SHOT_CACHE_DIR");
  EXPECT_EQ(shot_cache_folder("/farm/cache/surface.tsurf"), "/farm/cache");
  EXPECT_EQ(shot_cache_folder("surface.tsurf"), ".");
  EXPECT_EQ(shot_cache_folder(""), default_cache_folder());
  setenv("TSUN_SHOT_CACHE_DIR", "/local/scratch", 1);
  EXPECT_EQ(shot_cache_folder("/farm/cache/surface.tsurf"), "/local/scratch");
  setenv("TSUN_SHOT_CACHE_DIR", "none", 1);
  EXPECT_EQ(shot_cache_folder(""), "");
  if (saved)
    setenv("TSUN_SHOT_CACHE_DIR", keep.c_str(), 1);
  else
    unsetenv("TSUN_SHOT_CACHE_DIR");
}

}  // namespace
}  // namespace tsun
