#include "tsun/output/zip_deflate.h"

#include <gtest/gtest.h>
#include <libdeflate.h>
#include <zlib.h>

#include <random>
#include <vector>

namespace tsun {
namespace {

// What OpenEXR's zip blocks hold after its predictor: runs where a channel is smooth or
// constant, noise where a float's low bytes are.
std::vector<uint8_t> block_like_an_exrs(size_t n, uint32_t seed) {
  std::mt19937 random(seed);
  std::vector<uint8_t> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = i % 4096 < 1500 ? uint8_t(128) : uint8_t(random());
  return b;
}

// zlib's uncompress (libz's own: not replaced) gives back exactly what went in.
void expect_inflates_to(const std::vector<uint8_t>& stream, const std::vector<uint8_t>& source) {
  std::vector<uint8_t> back(source.size() + 1);
  unsigned long size = back.size();
  ASSERT_EQ(uncompress(back.data(), &size, stream.data(), stream.size()), Z_OK);
  back.resize(size);
  EXPECT_EQ(back, source);
}

TEST(ZipDeflate, EveryLevelIsAZlibStreamOfTheSameBytes) {
  for (size_t n : {size_t(0), size_t(1), size_t(1000), size_t(1920 * 13 * 4 * 16)}) {
    const std::vector<uint8_t> source = block_like_an_exrs(n, uint32_t(n));
    for (int level : {-1, 0, 1, 4, 6, 9}) {
      // OpenEXR's room for a block: its raw size, 1% and 100 bytes.
      std::vector<uint8_t> stream(n + n / 100 + 100);
      unsigned long size = stream.size();
      ASSERT_EQ(deflate_zlib_stream(stream.data(), &size, source.data(), n, level), Z_OK)
          << n << " bytes at level " << level;
      stream.resize(size);
      expect_inflates_to(stream, source);
      // The runs compress at every level but 0 (stored).
      if (n >= 1000 && level != 0) EXPECT_LT(size, n * 3 / 4) << n << " at " << level;
    }
  }
}

TEST(ZipDeflate, NoLargerThanZlibsOwnAtLevelOne) {
  // Levels 1-3 (ISA-L) within 2% of zlib's level 1 on a block like an EXR's (1% here; its
  // literals cost a little more on the noise), 4-9 (libdeflate) no larger than it.
  const std::vector<uint8_t> source = block_like_an_exrs(1920 * 13 * 4 * 16, 7);
  std::vector<uint8_t> ours(compressBound(source.size())), zlibs(ours.size());
  z_stream s{};
  ASSERT_EQ(deflateInit(&s, 1), Z_OK);
  s.next_in = const_cast<Bytef*>(source.data()), s.avail_in = uInt(source.size());
  s.next_out = zlibs.data(), s.avail_out = uInt(zlibs.size());
  ASSERT_EQ(deflate(&s, Z_FINISH), Z_STREAM_END);
  const unsigned long zlib_size = s.total_out;
  deflateEnd(&s);
  for (int level : {1, 3, 4, 9}) {
    unsigned long our_size = ours.size();
    ASSERT_EQ(deflate_zlib_stream(ours.data(), &our_size, source.data(), source.size(), level),
              Z_OK);
    EXPECT_LE(double(our_size), double(zlib_size) * (level <= 3 ? 1.02 : 1.0)) << level;
  }
}

TEST(ZipDeflate, TooLittleRoomAndBadLevelsAreZlibsErrors) {
  const std::vector<uint8_t> source = block_like_an_exrs(5000, 3);
  std::vector<uint8_t> stream(16);
  unsigned long size = stream.size();
  EXPECT_EQ(deflate_zlib_stream(stream.data(), &size, source.data(), source.size(), 1),
            Z_BUF_ERROR);
  size = stream.size();
  EXPECT_EQ(deflate_zlib_stream(stream.data(), &size, source.data(), source.size(), 10),
            Z_STREAM_ERROR);
  EXPECT_EQ(deflate_zlib_stream(stream.data(), &size, source.data(), source.size(), -2),
            Z_STREAM_ERROR);
}

TEST(ZipDeflate, OpenExrsCallsReachItInAProgramThatLinksIt) {
  // The linker exports a program's compress2 when a library it links (OpenEXR) calls one, so
  // this test program deflates its EXRs as the tsun executable does.
  EXPECT_EQ(exr_zip_deflater().rfind("ISA-L ", 0), 0u) << exr_zip_deflater();
  EXPECT_NE(exr_zip_deflater().find(LIBDEFLATE_VERSION_STRING), std::string::npos);
}

}  // namespace
}  // namespace tsun
