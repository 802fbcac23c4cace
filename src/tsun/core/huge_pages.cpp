#include "tsun/core/huge_pages.h"

#include <malloc.h>
#include <sys/mman.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define TSUN_OWN_OPERATOR_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TSUN_OWN_OPERATOR_NEW 0
#endif
#endif
#ifndef TSUN_OWN_OPERATOR_NEW
#define TSUN_OWN_OPERATOR_NEW 1
#endif

namespace tsun {
namespace {
constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kLarge = 2 * kHugePage;
constexpr int kKeptOnFree = 1 << 30;  // 1 GiB
}  // namespace

void use_huge_pages_for_large_blocks() {
  if (!TSUN_OWN_OPERATOR_NEW) return;
  mallopt(M_MMAP_THRESHOLD, int(kLarge));
  // Freed memory at the heap's top is kept for the next blocks rather than handed back (glibc
  // gives back all above 128 KiB once the threshold is fixed): a frame frees and takes again
  // hundreds of MB of blocks under 4 MiB (tiles' deposits, rows, lists), and each page handed
  // back was zeroed by the kernel again when next touched.
  mallopt(M_TRIM_THRESHOLD, kKeptOnFree);
}

bool huge_page_advice_built_in() {
  return TSUN_OWN_OPERATOR_NEW;
}

namespace {
// The mapping holding `bytes`: whole 2 MiB pages.
size_t mapped_size(size_t bytes) {
  return (bytes + kHugePage - 1) & ~(kHugePage - 1);
}
// Under ASan every block is calloc's, so the sanitizer still sees reads past a plane's end.
bool fresh_pages_for(size_t bytes) {
  return TSUN_OWN_OPERATOR_NEW && bytes >= kLarge;
}
}  // namespace

void* allocate_zeroed(size_t bytes) {
  if (!fresh_pages_for(bytes)) {
    if (void* p = std::calloc(std::max<size_t>(bytes, 1), 1)) return p;
    throw std::bad_alloc();
  }
  // Map a huge page more than needed and give back the slack on either side of the 2 MiB
  // boundary the block starts on.
  const size_t size = mapped_size(bytes);
  void* raw =
      mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const uintptr_t start = (uintptr_t(raw) + kHugePage - 1) & ~uintptr_t(kHugePage - 1);
  if (const size_t head = start - uintptr_t(raw)) munmap(raw, head);
  if (const size_t tail = kHugePage - (start - uintptr_t(raw)))
    munmap(reinterpret_cast<void*>(start + size), tail);
  void* p = reinterpret_cast<void*>(start);
  madvise(p, size, MADV_HUGEPAGE);
  return p;
}

void release_zeroed(void* p, size_t bytes) noexcept {
  if (!p) return;
  if (!fresh_pages_for(bytes))
    std::free(p);
  else
    munmap(p, mapped_size(bytes));
}

void fault_in_parallel(void* p, size_t bytes) {
  constexpr size_t kPage = 4096;
  if (bytes == 0) return;
  char* const base = static_cast<char*>(p);
  const uintptr_t first = uintptr_t(base) & ~uintptr_t(kPage - 1);
  const size_t pages = (uintptr_t(base) + bytes - 1 - first) / kPage + 1;
  // Chunks of 2 MiB: a huge page is faulted (and zeroed) whole by its first touch.
  constexpr size_t kChunk = kHugePage / kPage;
  tbb::parallel_for(size_t(0), (pages + kChunk - 1) / kChunk, [&](size_t c) {
    for (size_t i = c * kChunk; i < std::min(pages, (c + 1) * kChunk); ++i) {
      // The page's first byte inside the range (the first page may start before it).
      char* q = std::max(base, reinterpret_cast<char*>(first + i * kPage));
      *static_cast<volatile char*>(q) = 0;
    }
  });
}

}  // namespace tsun

#if TSUN_OWN_OPERATOR_NEW
namespace {

// A large block starts on a 2 MiB boundary (it is a fresh mapping, so the slack before it is
// address space, not memory), and its whole 2 MiB pages are advised: the advice is taken at
// their first touch.
void* allocate_large(size_t n) {
  constexpr size_t kPage = tsun::kHugePage;
  void* p = nullptr;
  if (posix_memalign(&p, kPage, n) != 0) return nullptr;
  if (const size_t whole = n & ~(kPage - 1)) madvise(p, whole, MADV_HUGEPAGE);
  return p;
}

void* allocate(size_t n) {
  if (n == 0) n = 1;
  for (;;) {
    if (void* p = n >= tsun::kLarge ? allocate_large(n) : std::malloc(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

void* allocate_nothrow(size_t n) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}

}  // namespace

// The replaceable allocation functions ([new.delete]): malloc and free, as the library's own
// are, with the advice above. The aligned forms stay the library's.
void* operator new(size_t n) {
  return allocate(n);
}
void* operator new[](size_t n) {
  return allocate(n);
}
void* operator new(size_t n, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n);
}
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
#endif
