#include "tsun/scene/frames.h"

#include <gtest/gtest.h>

#include <chrono>

#include "tsun/core/error.h"

namespace tsun {

TEST(Frames, SingleRangeStepAndList) {
  EXPECT_EQ(parse_frames("12"), (std::vector<int>{12}));
  EXPECT_EQ(parse_frames("1-4"), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(parse_frames("1-9x3"), (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(parse_frames("1,5,10-12"), (std::vector<int>{1, 5, 10, 11, 12}));
  EXPECT_EQ(parse_frames("-3--1"), (std::vector<int>{-3, -2, -1}));
  EXPECT_EQ(parse_frames("3,3,1-3"), (std::vector<int>{3, 1, 2}));  // duplicates dropped
}

TEST(Frames, BadListsAreInputErrors) {
  EXPECT_THROW(parse_frames("24-1"), InputError);
  EXPECT_THROW(parse_frames(""), InputError);
  EXPECT_THROW(parse_frames("1,,2"), InputError);
  EXPECT_THROW(parse_frames("a-b"), InputError);
  EXPECT_THROW(parse_frames("1-10x0"), InputError);
  EXPECT_THROW(parse_frames("1-999999999"), InputError);
}

TEST(Frames, PatternsPadAndReplaceEveryToken) {
  EXPECT_EQ(expand_frame_pattern("out/a.####.exr", 7), "out/a.0007.exr");
  EXPECT_EQ(expand_frame_pattern("a.#.exr", 123), "a.123.exr");
  EXPECT_EQ(expand_frame_pattern("a.$F4.exr", 12), "a.0012.exr");
  EXPECT_EQ(expand_frame_pattern("a.$F.exr", 12), "a.12.exr");
  EXPECT_EQ(expand_frame_pattern("f##/a.###.exr", 5), "f05/a.005.exr");
  EXPECT_EQ(expand_frame_pattern("a.####.exr", -5), "a.-0005.exr");
  EXPECT_TRUE(has_frame_token("x.$F4.exr"));
  EXPECT_FALSE(has_frame_token("x.exr"));
}

TEST(Frames, HugePaddingIsRefusedNotAllocated) {
  EXPECT_THROW(expand_frame_pattern("a.$F2000000000.exr", 1), InputError);
  EXPECT_THROW(expand_frame_pattern("a.$F33.exr", 1), InputError);
  EXPECT_THROW(expand_frame_pattern("a." + std::string(33, '#') + ".exr", 1), InputError);
  EXPECT_EQ(expand_frame_pattern("a.$F32.exr", 1).size(), 2u + 32 + 4);
}

// A million frames de-duplicated: a scan per frame (O(n^2)) took minutes; a set takes well
// under a second even in a sanitizer build.
TEST(Frames, AMillionFramesDeduplicateQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<int> f = parse_frames("1-999999");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(f.size(), 999999u);
  EXPECT_LT(seconds, 5.0);
}

}  // namespace tsun
