// Large blocks on transparent huge pages. A frame touches a few gigabytes of fresh memory (the
// paper's planes, the diffusion's buffers, the mesh, the surface cache), and each 4 KiB page
// of it costs a page fault the first time; on a virtual machine a fault is slow (about a tenth
// of a 1080p frame's whole command went to them). Blocks of 4 MiB and more start on a 2 MiB
// boundary and are advised to the kernel as huge-page memory (madvise MADV_HUGEPAGE: 2 MiB pages
// where the system allows, /sys/kernel/mm/transparent_hugepage/enabled 'always' or 'madvise'),
// which is 512 times fewer faults. Nothing changes where the system says 'never', or under the
// sanitizers.
#pragma once

namespace tsun {

// Call once, first thing in main(): has malloc hand out blocks of 4 MiB and more as fresh
// mappings (a fixed threshold, rather than glibc's sliding one), so the advice applies to them
// before they are first touched. The program's operator new does the advising; it is linked
// in with this function.
void use_huge_pages_for_large_blocks();

// Whether this build advises large blocks (false under ASan, whose allocator is its own).
bool huge_page_advice_built_in();

}  // namespace tsun
