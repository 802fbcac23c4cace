// Large blocks on transparent huge pages. A frame touches a few gigabytes of fresh memory (the
// paper's planes, the diffusion's buffers, the mesh, the surface cache), and each 4 KiB page
// of it costs a page fault the first time; on a virtual machine a fault is slow (about a tenth
// of a 1080p frame's whole command went to them). Blocks of 4 MiB and more start on a 2 MiB
// boundary and are advised to the kernel as huge-page memory (madvise MADV_HUGEPAGE: 2 MiB pages
// where the system allows, /sys/kernel/mm/transparent_hugepage/enabled 'always' or 'madvise'),
// which is 512 times fewer faults. Nothing changes where the system says 'never', or under the
// sanitizers.
#pragma once
#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace tsun {

// Call once, first thing in main(): has malloc hand out blocks of 4 MiB and more as fresh
// mappings (a fixed threshold, rather than glibc's sliding one), so the advice applies to them
// before they are first touched, and keep the smaller blocks' freed memory for reuse. The
// program's operator new does the advising; it is linked in with this function.
void use_huge_pages_for_large_blocks();

// Whether this build advises large blocks (false under ASan, whose allocator is its own).
bool huge_page_advice_built_in();

// `bytes` of zeros that nothing has written yet: fresh pages from the kernel (2 MiB-aligned and
// advised as huge pages) from 4 MiB on, calloc's below (and under ASan). Throws std::bad_alloc.
void* allocate_zeroed(size_t bytes);
void release_zeroed(void* p, size_t bytes) noexcept;

// Faults in the pages of [p, p + bytes) on every thread, a touch a page, before a serial loop
// fills them: the kernel's zeroing of fresh pages (most of what a fresh page costs on this
// virtual machine) is then shared between the cores, where the loop would pay it on one. The
// bytes must hold nothing yet: each page's first byte is written as zero.
void fault_in_parallel(void* p, size_t bytes);

// An allocator for buffers that must start as zeros (a float or int plane): a vector's
// resize(n) leaves the memory as allocate_zeroed() gave it instead of writing zeros over it, so
// a large buffer's pages are only faulted in, by the thread that first uses each, and pages
// never used cost nothing. For types whose zero bytes are their value-initialised value.
template <typename T>
struct ZeroPages {
  using value_type = T;
  ZeroPages() = default;
  template <typename U>
  ZeroPages(const ZeroPages<U>&) noexcept {}
  T* allocate(size_t n) { return static_cast<T*>(allocate_zeroed(n * sizeof(T))); }
  void deallocate(T* p, size_t n) noexcept { release_zeroed(p, n * sizeof(T)); }
  template <typename U>
  void construct(U*) noexcept {}  // value-initialised: the page's zeros are that value
  template <typename U, typename... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <typename U>
  bool operator==(const ZeroPages<U>&) const noexcept {
    return true;
  }
};

template <typename T>
using ZeroPagesVector = std::vector<T, ZeroPages<T>>;

}  // namespace tsun
