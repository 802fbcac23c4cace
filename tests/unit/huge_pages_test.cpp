// Large blocks on transparent huge pages (tsun/core/huge_pages.h): the program's operator new
// starts them on a 2 MiB boundary and advises them, which the kernel's record of the mapping
// shows (the 'hg' flag of /proc/self/smaps).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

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

}  // namespace
}  // namespace tsun
