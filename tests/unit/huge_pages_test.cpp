// Large blocks on transparent huge pages (tsun/core/huge_pages.h): the program's operator new
// starts them on a 2 MiB boundary and advises them, which the kernel's record of the mapping
// shows (the 'hg' flag of /proc/self/smaps); buffers on fresh zero pages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "tsun/core/grid.h"
#include "tsun/core/huge_pages.h"

namespace tsun {
namespace {

// The VmFlags of the mapping that holds address p ("" if none does).
std::string mapping_flags(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = uintptr_t(p) >= begin && uintptr_t(p) < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line.substr(8) + " ";
    }
  }
  return "";
}

TEST(HugePages, LargeBlocksStartOnAHugePageAndAreAdvised) {
  if (!huge_page_advice_built_in()) GTEST_SKIP() << "the sanitizers' allocator is their own";
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes((std::istreambuf_iterator<char>(thp)), std::istreambuf_iterator<char>());
  if (modes.empty() || modes.find("[never]") != std::string::npos)
    GTEST_SKIP() << "transparent huge pages are off on this system";
  use_huge_pages_for_large_blocks();
  auto large = std::make_unique<float[]>(size_t(3) << 20);  // 12 MiB
  EXPECT_EQ(uintptr_t(large.get()) % (uintptr_t(2) << 20), 0u);
  EXPECT_NE(mapping_flags(large.get()).find(" hg "), std::string::npos)
      << mapping_flags(large.get());
}

// Buffers that start as zeros without being written (ZeroPages, Grid): what is read back is
// zero, small and large, after use and release of earlier blocks, and a grid's other fills are
// written, -0 included (its bits are not zero's).
TEST(HugePages, ZeroedBuffersReadZeroAndGridsKeepTheirFill) {
  for (int round = 0; round < 3; ++round) {
    for (size_t n : {size_t(1), size_t(1000), size_t(3) << 20}) {  // 4 bytes to 12 MiB
      ZeroPagesVector<float> v;
      v.resize(n);
      size_t nonzero = 0;
      for (float x : v) nonzero += x != 0.0f || std::signbit(x);
      EXPECT_EQ(nonzero, 0u) << n << " floats, round " << round;
      std::fill(v.begin(), v.end(), 7.0f);  // dirty memory for the next round's blocks
    }
  }
  if (huge_page_advice_built_in()) {
    ZeroPagesVector<float> large;
    large.resize(size_t(3) << 20);
    EXPECT_EQ(uintptr_t(large.data()) % (uintptr_t(2) << 20), 0u);
  }
  for (int w : {3, 1500}) {  // 36 bytes and 9 MB
    const Grid<float> zero(w, 1500), one(w, 1500, 1.0f), negative_zero(w, 1500, -0.0f);
    size_t wrong = 0;
    for (size_t i = 0; i < zero.size(); ++i) {
      wrong += zero.data()[i] != 0.0f || std::signbit(zero.data()[i]);
      wrong += one.data()[i] != 1.0f;
      wrong += !std::signbit(negative_zero.data()[i]);
    }
    EXPECT_EQ(wrong, 0u) << w << " wide";
  }
}

TEST(HugePages, FaultingInParallelWritesOnlyEachPagesFirstByteInTheRange) {
  // 3 MiB and a ragged start and end inside a 5 MiB block of 0xab: every 4 KiB page the range
  // touches reads zero at its first byte in the range, and no other byte changes.
  std::vector<unsigned char> block(size_t(5) << 20, 0xab);
  const size_t from = 4096 * 7 + 123, bytes = (size_t(3) << 20) + 77;
  fault_in_parallel(block.data() + from, bytes);
  size_t zeros = 0, wrong = 0;
  for (size_t i = 0; i < block.size(); ++i) {
    const uintptr_t address = uintptr_t(block.data() + i);
    const bool in_range = i >= from && i < from + bytes;
    const bool first_of_page = in_range && (i == from || address % 4096 == 0);
    if (first_of_page) {
      zeros += block[i] == 0;
    } else {
      wrong += block[i] != 0xab;
    }
  }
  const size_t pages = (uintptr_t(block.data() + from + bytes - 1) / 4096) -
                       (uintptr_t(block.data() + from) / 4096) + 1;
  EXPECT_EQ(zeros, pages);
  EXPECT_EQ(wrong, 0u);
  fault_in_parallel(block.data(), 0);  // nothing to touch
  EXPECT_EQ(block[0], 0xab);
}

}  // namespace
}  // namespace tsun
