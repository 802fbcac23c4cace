// Cryptomatte ids and mattes against the specification's own examples (1.2.0, "Example code
// and conversions") and its rules.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "tsun/output/cryptomatte.h"

namespace tsun {
namespace {

TEST(Cryptomatte, HashesAndIdsAreTheSpecificationsExamples) {
  EXPECT_EQ(murmur3_32("torus"), 4053562365u);
  EXPECT_FLOAT_EQ(cryptomatte_id("torus"), -1.54943624832e+30f);
  // UTF-8 bytes are hashed, not code points.
  EXPECT_EQ(murmur3_32("\xd1\x80\xd0\xb0\xd0\xb2\xd0\xbd\xd0\xb8\xd0\xbd\xd0\xb0"), 2518896926u);
  EXPECT_FLOAT_EQ(cryptomatte_id("\xd1\x80\xd0\xb0\xd0\xb2\xd0\xbd\xd0\xb8\xd0\xbd\xd0\xb0"),
                  -1.31926312124e-25f);
  // Every tail length (0-3 bytes past the 4-byte blocks) and seeds, against the published test
  // vectors of the reference implementation.
  EXPECT_EQ(murmur3_32(""), 0u);
  EXPECT_EQ(murmur3_32("", 1), 0x514e28b7u);
  EXPECT_EQ(murmur3_32("", 0xffffffff), 0x81f16f39u);
  EXPECT_EQ(murmur3_32(std::string(4, '\0')), 0x2362f9deu);
  EXPECT_EQ(murmur3_32("a", 0x9747b28c), 0x7fa09ea6u);
  EXPECT_EQ(murmur3_32("aa", 0x9747b28c), 0x5d211726u);
  EXPECT_EQ(murmur3_32("aaa", 0x9747b28c), 0x283e0130u);
  EXPECT_EQ(murmur3_32("aaaa", 0x9747b28c), 0x5a97808au);
  EXPECT_EQ(murmur3_32("abcd", 0x9747b28c), 0xf0478627u);
  EXPECT_EQ(murmur3_32("Hello, world!", 0x9747b28c), 0x24884cbau);
  EXPECT_EQ(murmur3_32("abc"), 0xb3dd93fau);
  EXPECT_EQ(cryptomatte_hex(cryptomatte_id("torus")), "f19c73fd");  // 4053562365
}

TEST(Cryptomatte, IdsAreNeverNaNInfiniteZeroOrDenormal) {
  // Names whose hash has an exponent of 0 or 255 are the ones the rule moves: find some.
  int moved = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string name = "hemp_fiber/" + std::to_string(i);
    const uint32_t h = murmur3_32(name);
    const float id = cryptomatte_id(name);
    EXPECT_TRUE(std::isnormal(id)) << name;
    uint32_t bits;
    std::memcpy(&bits, &id, 4);
    const uint32_t e = h >> 23 & 255;
    if (e == 0 || e == 255) {
      ++moved;
      EXPECT_EQ(bits, h ^ (1u << 23)) << name;
    } else {
      EXPECT_EQ(bits, h) << name;
    }
  }
  EXPECT_GT(moved, 0);
}

TEST(Cryptomatte, RanksKeepTheLargestCoveragesFirstAndTheManifestNamesEveryId) {
  MatteImage m("CryptoStyle", {"outline", "hemp_fiber", "axe_cut"}, 2, 1, 2);
  m.set_row(0, [](int x, MatteImage::Coverage& c) {
    if (x == 0) c = {{0, 0.2f}, {1, 0.5f}, {2, 0.3f}};  // pixel 1 has no ink
  });
  const std::vector<std::string> names = m.channel_names();
  ASSERT_EQ(names.size(), 4u);
  EXPECT_EQ(names[0], "CryptoStyle00.R");
  EXPECT_EQ(names[3], "CryptoStyle00.A");
  std::vector<float> p(2 * 4, -1.0f);  // the two pixels, their four channels each
  m.fill(0, 1, p.data(), 4);
  EXPECT_EQ(p[0], cryptomatte_id("hemp_fiber"));
  EXPECT_FLOAT_EQ(p[1], 0.5f);
  EXPECT_EQ(p[2], cryptomatte_id("axe_cut"));
  EXPECT_FLOAT_EQ(p[3], 0.3f);
  for (size_t c = 0; c < 4; ++c) EXPECT_EQ(p[4 + c], 0.0f) << names[c];  // no ink: id 0
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", murmur3_32("CryptoStyle"));
  EXPECT_EQ(m.key(), std::string(hex, 7));
  const nlohmann::json manifest = nlohmann::json::parse(m.manifest());
  ASSERT_EQ(manifest.size(), 3u);
  for (const std::string name : {"outline", "hemp_fiber", "axe_cut"})
    EXPECT_EQ(manifest.at(name).get<std::string>(), cryptomatte_hex(cryptomatte_id(name)));
}

TEST(Cryptomatte, AStripHoldsEveryPixelsRanksAtItsStrideAndUnsetRowsAreEmpty) {
  // Three ranks: two layers, the last pair of the second always empty.
  MatteImage m("CryptoStroke", {"a", "b", "c", "d"}, 3, 2, 3);
  ASSERT_EQ(m.channel_names().size(), 8u);
  EXPECT_EQ(m.channel_names()[7], "CryptoStroke01.A");
  // Row 0 set twice (the second wins), pixel 0 without ink; row 1 never.
  m.set_row(0, [](int, MatteImage::Coverage& c) { c = {{3, 1.0f}}; });
  m.set_row(0, [](int x, MatteImage::Coverage& c) {
    if (x == 2) c = {{3, 0.1f}, {0, 0.6f}, {1, 0.2f}, {2, 0.1f}};
    if (x == 1) c = {{1, 0.0f}, {2, 0.75f}};
  });
  const size_t stride = 10;  // two floats after each pixel's eight are not the matte's
  std::vector<float> p(3 * 2 * stride, -1.0f);
  m.fill(0, 2, p.data(), stride);
  auto at = [&](int x, int y, size_t c) { return p[(size_t(y) * 3 + size_t(x)) * stride + c]; };
  // Pixel 2: the three largest, largest first; ties (c and d at 0.1) by the lower index.
  EXPECT_EQ(at(2, 0, 0), cryptomatte_id("a"));
  EXPECT_FLOAT_EQ(at(2, 0, 1), 0.6f);
  EXPECT_EQ(at(2, 0, 2), cryptomatte_id("b"));
  EXPECT_EQ(at(2, 0, 4), cryptomatte_id("c"));
  EXPECT_FLOAT_EQ(at(2, 0, 5), 0.1f);
  EXPECT_EQ(at(2, 0, 6), 0.0f);
  EXPECT_EQ(at(1, 0, 0), cryptomatte_id("c"));  // its zero coverage dropped
  EXPECT_FLOAT_EQ(at(1, 0, 1), 0.75f);
  for (size_t ch = 2; ch < 8; ++ch) EXPECT_EQ(at(1, 0, ch), 0.0f) << ch;
  // Pixel 0 had no ink, row 1 was never set: zeros; past the eight channels nothing is written.
  for (size_t ch = 0; ch < stride; ++ch) {
    EXPECT_EQ(at(0, 0, ch), ch >= 8 ? -1.0f : 0.0f) << ch;
    for (int x = 0; x < 3; ++x) EXPECT_EQ(at(x, 1, ch), ch >= 8 ? -1.0f : 0.0f) << x << " " << ch;
  }
  for (int x = 1; x < 3; ++x) EXPECT_EQ(at(x, 0, 8), -1.0f);
  // One row of the strip alone lands at the strip's start.
  std::vector<float> row(3 * stride, -1.0f);
  m.fill(0, 1, row.data(), stride);
  for (size_t i = 0; i < row.size(); ++i) EXPECT_EQ(row[i], p[i]) << i;
}

}  // namespace
}  // namespace tsun
