// parallel_checksum64: the same sum whether the bytes are in memory or read a piece at a time,
// on any thread count, and nothing when a piece cannot be read.
#include "tsun/core/hash.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <vector>

namespace tsun {
namespace {

std::vector<char> bytes_of_size(size_t n) {
  std::vector<char> b(n);
  for (size_t i = 0; i < n; ++i) b[i] = char((i * 2654435761u) >> 13);
  return b;
}

// Over no chunk, part of one, one exactly, and several with a short last one.
const size_t kSizes[] = {0, 1000, size_t(4) << 20, (size_t(4) << 20) * 3 + 12345};

TEST(ParallelChecksum, ReadPieceByPieceIsTheSumOfTheSameBytesInMemory) {
  for (size_t size : kSizes) {
    const std::vector<char> b = bytes_of_size(size);
    const uint64_t in_memory = parallel_checksum64(b.data(), b.size(), 7);
    const std::optional<uint64_t> read =
        parallel_checksum64(size, 7, [&](size_t begin, size_t n, char* into) {
          std::memcpy(into, b.data() + begin, n);
          return true;
        });
    ASSERT_TRUE(read.has_value()) << size;
    EXPECT_EQ(*read, in_memory) << size;
    EXPECT_NE(parallel_checksum64(b.data(), b.size(), 8), in_memory) << "the seed counts";
  }
}

TEST(ParallelChecksum, TheSameOnOneThreadAndAFlippedByteChangesIt) {
  std::vector<char> b = bytes_of_size(kSizes[3]);
  const uint64_t all = parallel_checksum64(b.data(), b.size());
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    EXPECT_EQ(parallel_checksum64(b.data(), b.size()), all);
  }
  b[(size_t(4) << 20) * 2 + 5] ^= 1;  // in the third chunk
  EXPECT_NE(parallel_checksum64(b.data(), b.size()), all);
}

TEST(ParallelChecksum, APieceThatCannotBeReadGivesNothing) {
  const std::vector<char> b = bytes_of_size(kSizes[3]);
  const std::optional<uint64_t> read =
      parallel_checksum64(b.size(), 0, [&](size_t begin, size_t n, char* into) {
        std::memcpy(into, b.data() + begin, n);
        return begin + n < b.size();  // the last piece fails
      });
  EXPECT_FALSE(read.has_value());
}

}  // namespace
}  // namespace tsun
