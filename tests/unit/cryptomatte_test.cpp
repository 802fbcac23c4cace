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
  std::vector<std::pair<uint32_t, float>> c{{0, 0.2f}, {1, 0.5f}, {2, 0.3f}};
  m.set(0, 0, c);
  std::vector<std::pair<uint32_t, float>> none;
  m.set(1, 0, none);
  const auto ch = m.channels();
  ASSERT_EQ(ch.size(), 4u);
  EXPECT_EQ(ch[0].first, "CryptoStyle00.R");
  EXPECT_EQ(ch[3].first, "CryptoStyle00.A");
  EXPECT_EQ(ch[0].second[0], cryptomatte_id("hemp_fiber"));
  EXPECT_FLOAT_EQ(ch[1].second[0], 0.5f);
  EXPECT_EQ(ch[2].second[0], cryptomatte_id("axe_cut"));
  EXPECT_FLOAT_EQ(ch[3].second[0], 0.3f);
  for (const auto& [name, p] : ch) EXPECT_EQ(p[1], 0.0f) << name;  // no ink: id 0
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", murmur3_32("CryptoStyle"));
  EXPECT_EQ(m.key(), std::string(hex, 7));
  const nlohmann::json manifest = nlohmann::json::parse(m.manifest());
  ASSERT_EQ(manifest.size(), 3u);
  for (const std::string name : {"outline", "hemp_fiber", "axe_cut"})
    EXPECT_EQ(manifest.at(name).get<std::string>(), cryptomatte_hex(cryptomatte_id(name)));
}

}  // namespace
}  // namespace tsun
